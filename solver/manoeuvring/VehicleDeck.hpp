#pragma once
// Reads a vehicle coefficient file (YAML) into a VehicleConfig. Keys (SI; angles in deck
// tables and actuator limits in degrees, derivatives per radian as the literature gives):
//
//   name, length, density, gravity, mass, displaced_volume (m³, or "neutral": m/ρ),
//   inertia: [Ixx, Iyy, Izz], products_of_inertia: [Ixy, Ixz, Iyz] (kg m², about the
//   origin, Ixy = ∫ x y dm; default 0), centre_of_gravity: [x, y, z],
//   centre_of_buoyancy: [x, y, z]
//   derivatives: { Yv: -0.02065, ... }          # prime system, HydroDerivatives names
//                 (a product's factors in any order, each term once)
//   actuators: { rudder | stern_planes | bow_planes:
//                { max_angle_deg, max_rate_deg_s, time_constant_s } }
//   propulsion: { kind: direct }
//             | { kind: thrust_table, rate: [n...], speed: [u...], thrust: [[T...]...],
//                 thrust_deduction }
//             | { kind: open_water, diameter, wake_fraction, thrust_deduction,
//                 advance_ratio: [J...], kt: [KT...], max_rate }
//   cross_flow_drag: { cd, x: [...], radius: [...] }
//   lifting_surfaces: [ { channel: rudder|stern_planes|bow_planes, position: [x, y, z],
//                         lift_axis: y|z, area, alpha_deg: [...], cl: [...], cd: [...] } ]
//
// Any other key, at any level, throws ManoeuvringError naming the file, line and key; an
// unknown derivative name throws UnknownCoefficientError (whose message adds the file).

#include "solver/manoeuvring/SubmarineModel.hpp"

#include <filesystem>
#include <string_view>

namespace YAML {
class Node;
}

namespace freerun::manoeuvring {

VehicleConfig loadVehicle(const std::filesystem::path& file);
VehicleConfig parseVehicle(std::string_view yaml, const std::string& source = "<string>");
/// The same from an already parsed mapping (a vehicle written inline in a manoeuvre deck):
/// line numbers are those of the node's marks, in the file named `source`.
VehicleConfig readVehicle(const YAML::Node& root, const std::string& source);

} // namespace freerun::manoeuvring
