#pragma once
// The schema of mtsflow case files, and the names of the enumerations it uses.
#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "io/case/case.hpp"
#include "io/case/schema.hpp"

namespace mtsflow::io {

template <class E>
using NamedValue = std::pair<std::string_view, E>;

inline constexpr std::array<NamedValue<MeshSource>, 7> mesh_source_names{{
    {"file", MeshSource::file},
    {"structured_box", MeshSource::structured_box},
    {"gmsh_box", MeshSource::gmsh_box},
    {"gmsh_sphere_shell", MeshSource::gmsh_sphere_shell},
    {"gmsh_flat_plate", MeshSource::gmsh_flat_plate},
    {"gmsh_airfoil", MeshSource::gmsh_airfoil},
    {"reference", MeshSource::reference},
}};

inline constexpr std::array<NamedValue<mesh::BoxPattern>, 5> box_pattern_names{{
    {"tet", mesh::BoxPattern::tet},
    {"pyramid", mesh::BoxPattern::pyramid},
    {"prism", mesh::BoxPattern::prism},
    {"hex", mesh::BoxPattern::hex},
    {"mixed", mesh::BoxPattern::mixed},
}};

inline constexpr std::array<NamedValue<mesh::MotionKind>, 4> motion_kind_names{{
    {"fixed", mesh::MotionKind::fixed},
    {"rigid", mesh::MotionKind::rigid},
    {"pitch", mesh::MotionKind::pitch},
    {"deform", mesh::MotionKind::deform},
}};

inline constexpr std::array<NamedValue<FlowMode>, 2> flow_mode_names{{
    {"steady", FlowMode::steady},
    {"unsteady", FlowMode::unsteady},
}};

/// [flow] time_scheme: the physical time schemes of unsteady flow.
inline constexpr std::array<NamedValue<flow::TimeScheme>, 2> time_scheme_names{{
    {"bdf2", flow::TimeScheme::bdf2},
    {"bdf1", flow::TimeScheme::bdf1},
}};

inline constexpr std::array<NamedValue<InitialState>, 2> initial_state_names{{
    {"freestream", InitialState::freestream},
    {"steady", InitialState::steady},
}};

/// [flow] symmetry and slip_wall: the weak (flux) condition only, or also imposed strongly.
inline constexpr std::array<NamedValue<bool>, 2> imposition_names{{
    {"weak", false},
    {"strong", true},
}};

/// The root table of a case file.
const schema::Key& case_schema();

/// The Markdown reference of the case format (the generated part of docs/case-format.md).
std::string case_schema_markdown();

}  // namespace mtsflow::io
