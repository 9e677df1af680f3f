// The summary of termes-bench: per (compiler, family, size) the mean, minimum and maximum time,
// and per (compiler, family) the slope of the least-squares line through log10(mean seconds)
// against log10(locations), as fitted in Fig. 4 (slope 1: linear time; 2: quadratic).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scaling/run_record.hpp"

namespace termes::scaling {

struct SizeSummary {
  std::string compiler;
  std::string family;
  std::uint32_t size = 0;
  double mean_locations = 0;  // random families may differ from run to run
  std::uint32_t runs = 0;
  std::array<std::uint32_t, std::size(all_run_statuses)> status_counts{};  // by RunStatus
  // Over the finished runs (map, unbuildable, undecided) only; 0 when none finished.
  std::uint32_t finished_runs = 0;
  double mean_seconds = 0;
  double min_seconds = 0;
  double max_seconds = 0;
  std::uint64_t max_peak_rss_kb = 0;  // over all runs

  std::uint32_t count(RunStatus status) const {
    return status_counts[static_cast<std::size_t>(status)];
  }
  // Every run finished within the limit: the size belongs on the fitted line.
  bool complete() const { return runs > 0 && finished_runs == runs; }
};

// Groups runs by (compiler, family, size); series in order of first appearance, sizes ascending.
std::vector<SizeSummary> summarize_by_size(std::span<const RunRecord> records);

// The sizes of one (compiler, family) series, split out of summarize_by_size's result.
struct SeriesSummary {
  std::string compiler;
  std::string family;
  std::vector<SizeSummary> sizes;
};
std::vector<SeriesSummary> group_series(const std::vector<SizeSummary>& sizes);

struct LogLogFit {
  double slope = 0;
  double intercept = 0;  // log10(seconds) at 1 location
  double r_squared = 0;
  std::size_t points = 0;
  double from_locations = 0;
  double to_locations = 0;
};

// Least squares through (log10 mean_locations, log10 mean_seconds) of the complete sizes with
// at least `min_locations` locations and a positive mean time; nullopt for fewer than 2 points.
std::optional<LogLogFit> fit_log_log(std::span<const SizeSummary> sizes, double min_locations);

// The summary as a table, one line per size and one slope line per series, for people to read:
//   compiler   family  size  locations  runs  outcome  mean_s  min_s  max_s  peak_MB
std::string format_summary(std::span<const RunRecord> records, double fit_min_locations);

}  // namespace termes::scaling
