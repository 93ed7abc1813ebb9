#pragma once
// The participants of a run besides the flow (app/flow_participant.hpp), and how a run is made of
// them (run_command.cpp builds them from the case and wires their exchanges).
#include <filesystem>
#include <memory>
#include <vector>

#include "app/flow_participant.hpp"
#include "app/grids.hpp"
#include "app/participant.hpp"
#include "io/case/case.hpp"

namespace mtsflow::app {

/// Component grids moving with their prescribed motion (runs without a flow).
std::unique_ptr<Participant> make_grid_participant(std::vector<PreparedGrid> grids,
                                                   const coupling::Clock& clock,
                                                   const std::filesystem::path& out);
/// The wing's modal structure; with `flow`, coupled with it in both directions.
std::unique_ptr<Participant> make_structure_participant(const io::StructureSpec& spec,
                                                        const coupling::Clock& clock,
                                                        const std::filesystem::path& out,
                                                        FlowParticipant* flow);
/// The 6-DOF store; with `flow`, the flow's grid moves with it and its loads drive it.
std::unique_ptr<Participant> make_rigid_participant(const io::Case& c, const coupling::Clock& clock,
                                                    const std::filesystem::path& out,
                                                    FlowParticipant* flow);

}  // namespace mtsflow::app
