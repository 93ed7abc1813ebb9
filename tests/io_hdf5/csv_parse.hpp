#pragma once
// Parses a history CSV copy (no quoted fields) for the tests.
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace mtsflow::io::test {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::int64_t> step;
  std::vector<double> time_s;
  std::vector<std::vector<double>> values;  // values[column][row]
};

inline std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  return fields;
}

inline CsvTable parse_csv(const std::string& text) {
  CsvTable table;
  std::stringstream stream(text);
  std::string line;
  std::getline(stream, line);
  table.header = split_commas(line);
  table.values.resize(table.header.size() - 2);
  while (std::getline(stream, line)) {
    const std::vector<std::string> fields = split_commas(line);
    table.step.push_back(std::stoll(fields.at(0)));
    table.time_s.push_back(std::strtod(fields.at(1).c_str(), nullptr));
    for (std::size_t c = 0; c < table.values.size(); ++c)
      table.values[c].push_back(std::strtod(fields.at(c + 2).c_str(), nullptr));
  }
  return table;
}

}  // namespace mtsflow::io::test
