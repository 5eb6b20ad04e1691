// sepia-sim's report: report.json under --out (its keys are listed in README.md) and the
// summary lines on stdout.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cluster_run.h"
#include "sim_display.h"
#include "sim_frames.h"
#include "sim_options.h"

namespace sepia {

struct RunTimes {
  double wall_seconds = 0.0;         // the whole run but writing report.json
  double golden_wall_seconds = 0.0;  // the display's pixel-wise golden composition
};

// This process's CPU time so far, user and system, every thread's.
double process_cpu_seconds();

// The rtl boards' simulation speed against a plain C++ loop around the same board, run
// now (prints its line); null when no rtl board ran.
nlohmann::json measure_simulation_speed(const SimOptions& opt, const ClusterResult& r);

nlohmann::json make_report(const SimOptions& opt, const RunScene& scene, const ClusterResult& r,
                           const DisplayResult& d, const std::vector<std::string>& trace_paths,
                           const nlohmann::json& speed, const RunTimes& times);

// Writes the report and prints the summary; returns the report's path.
std::string write_report(const SimOptions& opt, const RunScene& scene, const nlohmann::json& report,
                         const ClusterResult& r, const DisplayResult& d, const RunTimes& times);

}  // namespace sepia
