// SPDX-License-Identifier: Apache-2.0
#include "plan_outputs.hpp"

#include <charconv>
#include <optional>
#include <ostream>

#include "cli_values.hpp"
#include "drift_plan.hpp"
#include "file_guard.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/io/path_io.hpp"
#include "ghpf/io/vtk.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/render/plan_picture.hpp"
#include "ghpf/render/volume_picture.hpp"
#include "report_format.hpp"

namespace ghpf::cli {
namespace {

// ---- before any work ------------------------------------------------------------------------

/// A map writes its fields as .npy; a volume also as legacy VTK (ParaView).
template <int D>
void check_field_file(const std::string& file, std::string_view option) {
  if constexpr (D == 2) {
    check_output_file(file, option, {".npy"});
  } else {
    check_output_file(file, option, {".vtk", ".npy"});
  }
}

/// Every output file with the option that names it, sidecars included, so that two outputs
/// can never overwrite each other.
template <int D>
std::vector<NamedFile> planned_files(const PlanArgs& a) {
  std::vector<NamedFile> files;
  if (!a.path_file.empty()) files.push_back({"--path", a.path_file});
  for (const auto& [option, file] :
       {std::pair<std::string, std::string>{"--potential", a.potential_file},
        std::pair<std::string, std::string>{"--policy", a.policy_file}}) {
    if (file.empty()) continue;
    files.push_back({option, file});
    if (lower_extension(file) == ".npy")
      files.push_back({option + " (sidecar)", io::sidecar_path(file)});
  }
  if (!a.png_file.empty()) files.push_back({"--png", a.png_file});
  for (auto& file : drift_output_files(a.drift)) files.push_back(std::move(file));
  return files;
}

std::vector<NamedFile> planned_inputs(const PlanArgs& a) {
  std::vector<NamedFile> files = problem_input_files(a);
  if (!a.starts_file.empty()) files.push_back({"--starts", a.starts_file});
  for (auto& file : drift_input_files(a.drift)) files.push_back(std::move(file));
  return files;
}

// ---- fields ---------------------------------------------------------------------------------

/// The .npy shape of a field with `components` values per cell: (ny, nx) or (nz, ny, nx), the
/// components last.
template <int D>
std::vector<std::size_t> npy_shape(const Geometry<D>& g, std::size_t components) {
  std::vector<std::size_t> shape;
  for (int axis = D - 1; axis >= 0; --axis)
    shape.push_back(static_cast<std::size_t>(g.extent(axis)));
  if (components > 1) shape.push_back(components);
  return shape;
}

void write_sidecar(const std::string& file, const GridGeometry& g,
                   const std::vector<std::size_t>& shape, const std::string& quantity,
                   const std::string& units) {
  io::write_grid_sidecar(file, g, shape, quantity, units);
}

void write_sidecar(const std::string& file, const VolumeGeometry& g,
                   const std::vector<std::size_t>& shape, const std::string& quantity,
                   const std::string& units) {
  io::write_volume_sidecar(file, g, shape, quantity, units);
}

/// Writes `values` (`components` per cell, cell-major) as .npy with its sidecar.
template <int D>
void write_npy_field(const std::string& file, const char* kind, const Geometry<D>& g,
                     const std::vector<double>& values, std::size_t components,
                     const std::string& quantity, const std::string& units, Written& written) {
  const std::vector<std::size_t> shape = npy_shape(g, components);
  io::write_npy(file, values, shape);
  write_sidecar(file, g, shape, quantity, units);
  written.emplace_back(kind, file);
  written.emplace_back(std::string(kind) + "_sidecar", io::sidecar_path(file).string());
}

bool is_vtk(const std::string& file) {
  return lower_extension(file) == ".vtk";
}

/// V and the cell states as legacy VTK cell data, for ParaView.
void write_vtk_potential(const std::string& file, const VolumePotential& pot) {
  std::vector<io::VtkCellArray> arrays;
  arrays.push_back({"V", 1, [&](std::size_t n, double* out) { out[0] = pot.v.storage()[n]; }});
  arrays.push_back({"state", 1, [&](std::size_t n, double* out) {
                      out[0] = static_cast<double>(pot.state.storage()[n]);
                    }});
  io::write_vtk_volume(file, pot.v.geometry(), arrays,
                       "ghpf potential V (V(start)=1, V(goal)=0); state 0 forbidden 1 excluded 2 "
                       "active 3 source 4 sink");
}

void write_vtk_policy(const std::string& file, const Field<Vec3, 3>& policy) {
  std::vector<io::VtkCellArray> arrays;
  arrays.push_back({"u", 3, [&](std::size_t n, double* out) {
                      const Vec3 u = policy.storage()[n];
                      out[0] = u.x;
                      out[1] = u.y;
                      out[2] = u.z;
                    }});
  io::write_vtk_volume(file, policy.geometry(), arrays,
                       "ghpf policy u = -grad V at voxel centres, 1/m");
}

template <int D>
std::vector<double> flatten(const Field<Vec<D>, D>& field) {
  std::vector<double> data;
  data.reserve(static_cast<std::size_t>(D) * field.storage().size());
  for (const Vec<D>& u : field.storage()) {
    for (int axis = 0; axis < D; ++axis) data.push_back(u[axis]);
  }
  return data;
}

// ---- paths ----------------------------------------------------------------------------------

// The shortest text that reads back to the same double, as in the single-path CSV.
std::string shortest(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

template <int D>
Json point_json(const Vec<D>& p) {
  Json j = {{"x", p.x}, {"y", p.y}};
  if constexpr (D == 3) j["z"] = p.z;
  return j;
}

// One entry of ghpf.paths/1 as text: its small keys, then the path's own JSON spliced in, so the
// document of many paths is never held as one JSON tree (a pose's tree is ~1 KB).
template <int D>
std::string path_entry(const PlanStart<D>& s, const BasicTracedPath<D>& path, std::size_t index,
                       const std::string& frame) {
  Json entry = {{"index", index}, {"start", point_json<D>(s.point)}};
  if (s.line > 0) entry["line"] = s.line;
  entry["reached_goal"] = path.reached_goal();
  std::string text = entry.dump();
  text.pop_back();  // the closing brace
  text += ",\"path\":";
  text += io::path_json(std::span<const Vec<D>>(path.points), frame, -1);
  text += '}';
  return text;
}

template <int D>
void write_paths(const PlanArgs& a, const PlanOutcome<D>& r) {
  // One start from --start: the single-path file.
  if (a.starts_file.empty()) {
    io::write_path(a.path_file, std::span<const Vec<D>>(r.paths.front().points), a.frame_id);
    return;
  }
  // Streamed into the file one path at a time: memory grows with the points, not the starts.
  const bool csv = lower_extension(a.path_file) == ".csv";
  io::write_file_atomically(a.path_file, [&](std::ostream& out) {
    if (csv) {
      out << (D == 2 ? "path,x,y\n" : "path,x,y,z\n");
      for (std::size_t k = 0; k < r.paths.size(); ++k) {
        for (const Vec<D>& q : r.paths[k].points) {
          out << k;
          for (int axis = 0; axis < D; ++axis) out << ',' << shortest(q[axis]);
          out << '\n';
        }
      }
      return;
    }
    const Json head = {{"schema", "ghpf.paths/1"}, {"header", {{"frame_id", a.frame_id}}}};
    std::string text = head.dump();
    text.pop_back();
    out << text << ",\"paths\":[";
    for (std::size_t k = 0; k < r.paths.size(); ++k) {
      out << (k ? ",\n" : "\n") << path_entry(r.starts[k], r.paths[k], k, a.frame_id);
    }
    out << "\n]}\n";
  });
}

// ---- the picture ----------------------------------------------------------------------------

template <int D>
struct Products {
  std::optional<Field<Vec<D>, D>> policy;
  std::optional<render::RgbImage> picture;
};

template <int D>
Products<D> make_products(const PlanArgs& a, const LoadedGrid<D>& map, const PlanOutcome<D>& r,
                          const BasicEndpoint<D>& goal, const BasicDriftOutcome<D>* drift) {
  Products<D> out;
  render::PictureOptions options;
  options.max_side_px = a.png_size;
  options.contour_count = a.contours;
  if constexpr (D == 2) {
    const bool arrows = !a.png_file.empty() && !a.no_arrows;
    const bool drift_arrows = arrows && drift != nullptr && !a.drift.policy_arrows;
    if (!a.policy_file.empty() || (arrows && !drift_arrows)) {
      out.policy = Policy<D>(r.potential).at_cell_centres();
    }
    if (a.png_file.empty()) return out;
    render::PlanScene scene;
    scene.fitness = &map.fitness;
    scene.potential = &r.potential;
    scene.policy = arrows && out.policy ? &*out.policy : nullptr;
    scene.drift = drift_arrows ? &drift->drift.field : nullptr;
    for (const BasicTracedPath<D>& path : r.paths) scene.paths.push_back(path.points);
    // The drift-blind path beside the drift-aware one (drawn second, thinner).
    if (drift != nullptr) scene.paths.push_back(drift->blind.path.points);
    for (const PlanStart<D>& s : r.starts) scene.starts.push_back(s.point);
    scene.goals.push_back(goal.point);
    options.arrows = arrows;
    out.picture = render::draw_plan(scene, options);
  } else {
    if (!a.policy_file.empty()) out.policy = Policy<D>(r.potential).at_cell_centres();
    if (a.png_file.empty()) return out;
    render::VolumeScene scene;
    scene.fitness = &map.fitness;
    scene.potential = &r.potential;
    for (const BasicTracedPath<D>& path : r.paths) scene.paths.push_back(path.points);
    if (drift != nullptr) scene.paths.push_back(drift->blind.path.points);
    for (const PlanStart<D>& s : r.starts) scene.starts.push_back(s.point);
    scene.goal = goal.point;
    out.picture = render::draw_volume_plan(scene, options);
  }
  return out;
}

}  // namespace

template <int D>
void check_plan_outputs(const PlanArgs& a) {
  if (!a.path_file.empty()) check_output_file(a.path_file, "--path", {".json", ".csv"});
  if (!a.potential_file.empty()) check_field_file<D>(a.potential_file, "--potential");
  if (!a.policy_file.empty()) check_field_file<D>(a.policy_file, "--policy");
  if (!a.png_file.empty()) check_output_file(a.png_file, "--png", {".png"});
  check_no_overwrite(planned_inputs(a), planned_files<D>(a));
}

template <int D>
std::string potential_meaning(const PlanArgs& a) {
  if (a.objective == "risk") return "risk potential v (metres of risk to the goal, v(goal)=0)";
  if (a.setting == "neumann") return "potential V (dimensionless, V(start)=1, V(goal)=0)";
  return "potential V of the " + a.setting + " setting (dimensionless, V(goal)=0, 1 in forbidden " +
         kCellWord<D> + "s)";
}

template <int D>
Written write_plan_outputs(const PlanArgs& a, const LoadedGrid<D>& map, const PlanOutcome<D>& r,
                           const BasicEndpoint<D>& goal, const BasicDriftOutcome<D>* drift) {
  // Everything computed before the first file is written: a failure leaves nothing half done.
  const Products<D> products = make_products(a, map, r, goal, drift);
  Written written;
  if (drift != nullptr) write_drift_outputs(a.drift, *drift, written);
  if (!a.path_file.empty()) {
    write_paths(a, r);
    written.emplace_back(a.starts_file.empty() ? "path" : "paths", a.path_file);
  }
  const Geometry<D>& g = r.potential.v.geometry();
  if (!a.potential_file.empty()) {
    if constexpr (D == 3) {
      if (is_vtk(a.potential_file)) {
        write_vtk_potential(a.potential_file, r.potential);
        written.emplace_back("potential", a.potential_file);
      }
    }
    if (!is_vtk(a.potential_file)) {
      write_npy_field(a.potential_file, "potential", g, r.potential.v.storage(), 1,
                      potential_meaning<D>(a), a.objective == "risk" ? "m" : "1", written);
    }
  }
  if (!a.policy_file.empty()) {
    if constexpr (D == 3) {
      if (is_vtk(a.policy_file)) {
        write_vtk_policy(a.policy_file, *products.policy);
        written.emplace_back("policy", a.policy_file);
      }
    }
    if (!is_vtk(a.policy_file)) {
      write_npy_field(a.policy_file, "policy", g, flatten<D>(*products.policy), D,
                      D == 2 ? "policy u = -grad V at cell centres, [u_x, u_y]"
                             : "policy u = -grad V at voxel centres, [u_x, u_y, u_z]",
                      "1/m", written);
    }
  }
  if (products.picture) {
    io::write_png(a.png_file, *products.picture);
    written.emplace_back("png", a.png_file);
  }
  return written;
}

template void check_plan_outputs<2>(const PlanArgs&);
template void check_plan_outputs<3>(const PlanArgs&);
template std::string potential_meaning<2>(const PlanArgs&);
template std::string potential_meaning<3>(const PlanArgs&);
template Written write_plan_outputs<2>(const PlanArgs&, const LoadedGrid<2>&, const PlanOutcome<2>&,
                                       const BasicEndpoint<2>&, const BasicDriftOutcome<2>*);
template Written write_plan_outputs<3>(const PlanArgs&, const LoadedGrid<3>&, const PlanOutcome<3>&,
                                       const BasicEndpoint<3>&, const BasicDriftOutcome<3>*);

}  // namespace ghpf::cli
