// SPDX-License-Identifier: Apache-2.0
// The parts of the `ghpf` Python module, each bound by one function (module.cpp calls them).
#pragma once

#include <pybind11/pybind11.h>

namespace ghpf::python {

/// ghpf.Error and its subclasses, one per ErrorCode, and the C++-to-Python translation.
void bind_errors(pybind11::module_& m);
/// ghpf.Map, load_map, read_scenarios, write_path.
void bind_maps(pybind11::module_& m);
/// ghpf.PathMetrics, evaluate_path.
void bind_metrics(pybind11::module_& m);
/// ghpf.SolveReport, Potential, Trace, PlanResult, VolumePotential, VolumePlanResult: results
/// over ghpf's own storage.
void bind_results(pybind11::module_& m);
/// ghpf.solve, plan, policy, trace and their result types.
void bind_solve(pybind11::module_& m);

/// ghpf.Planner, the planner session, and its SessionReport.
void bind_planner(pybind11::module_& m);

/// ghpf.plan_drift, the drift generators and DriftPlanResult (section IV).
void bind_drift(pybind11::module_& m);

/// ghpf.Volume, load_volume, solve_volume, plan_volume, VolumePlanner (3D, z up).
void bind_volume(pybind11::module_& m);

/// ghpf.astar, DStarLite, fast_marching, fast_marching_path and their results (`ghpf compare`).
void bind_baselines(pybind11::module_& m);

/// ghpf.simulate and its results (`ghpf simulate`, docs/simulate.md).
void bind_simulate(pybind11::module_& m);

/// The map tools on arrays (`ghpf map ...`, docs/maptools.md).
void bind_maptools(pybind11::module_& m);

/// ghpf.draw_plan, write_png: the pictures of `ghpf plan --png`.
void bind_render(pybind11::module_& m);

}  // namespace ghpf::python
