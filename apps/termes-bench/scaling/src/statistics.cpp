#include "scaling/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include <fmt/format.h>

namespace termes::scaling {

std::vector<SizeSummary> summarize_by_size(std::span<const RunRecord> records) {
  // Series in order of first appearance; within a series, sizes ascending.
  std::vector<std::pair<std::string, std::string>> series_order;
  std::map<std::tuple<std::size_t, std::uint32_t>, SizeSummary> by_size;
  std::map<std::tuple<std::size_t, std::uint32_t>, double> location_sums;
  for (const RunRecord& r : records) {
    const std::pair<std::string, std::string> key{r.compiler, r.family};
    auto found = std::find(series_order.begin(), series_order.end(), key);
    if (found == series_order.end()) found = series_order.insert(series_order.end(), key);
    const auto slot = std::tuple{static_cast<std::size_t>(found - series_order.begin()), r.size};
    SizeSummary& s = by_size[slot];
    if (s.runs == 0) {
      s.compiler = r.compiler;
      s.family = r.family;
      s.size = r.size;
      s.min_seconds = std::numeric_limits<double>::infinity();
    }
    ++s.runs;
    ++s.status_counts[static_cast<std::size_t>(r.status)];
    location_sums[slot] += static_cast<double>(r.locations);
    s.max_peak_rss_kb = std::max(s.max_peak_rss_kb, r.peak_rss_kb);
    if (finished(r.status)) {
      ++s.finished_runs;
      s.mean_seconds += r.seconds;  // a sum until the end
      s.min_seconds = std::min(s.min_seconds, r.seconds);
      s.max_seconds = std::max(s.max_seconds, r.seconds);
    }
  }
  std::vector<SizeSummary> summaries;
  for (auto& [slot, s] : by_size) {
    s.mean_locations = location_sums[slot] / s.runs;
    if (s.finished_runs > 0)
      s.mean_seconds /= s.finished_runs;
    else
      s.min_seconds = 0;
    summaries.push_back(std::move(s));
  }
  return summaries;
}

std::vector<SeriesSummary> group_series(const std::vector<SizeSummary>& sizes) {
  std::vector<SeriesSummary> series;
  for (const SizeSummary& s : sizes) {
    if (series.empty() || series.back().compiler != s.compiler || series.back().family != s.family)
      series.push_back({s.compiler, s.family, {}});
    series.back().sizes.push_back(s);
  }
  return series;
}

std::optional<LogLogFit> fit_log_log(std::span<const SizeSummary> sizes, double min_locations) {
  std::vector<std::pair<double, double>> points;  // (log10 locations, log10 seconds)
  LogLogFit fit;
  for (const SizeSummary& s : sizes) {
    if (!s.complete() || s.mean_locations < min_locations || s.mean_locations <= 0 ||
        s.mean_seconds <= 0)
      continue;
    points.emplace_back(std::log10(s.mean_locations), std::log10(s.mean_seconds));
    fit.from_locations = points.size() == 1 ? s.mean_locations : fit.from_locations;
    fit.to_locations = s.mean_locations;
  }
  if (points.size() < 2) return std::nullopt;
  const double n = static_cast<double>(points.size());
  double mean_x = 0, mean_y = 0;
  for (const auto& [x, y] : points) {
    mean_x += x / n;
    mean_y += y / n;
  }
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& [x, y] : points) {
    sxx += (x - mean_x) * (x - mean_x);
    sxy += (x - mean_x) * (y - mean_y);
    syy += (y - mean_y) * (y - mean_y);
  }
  if (sxx <= 0) return std::nullopt;  // all points at one size
  fit.points = points.size();
  fit.slope = sxy / sxx;
  fit.intercept = mean_y - fit.slope * mean_x;
  fit.r_squared = syy > 0 ? (sxy * sxy) / (sxx * syy) : 1;
  return fit;
}

namespace {

// "10 map", "7 map, 3 undecided", "1 timeout".
std::string outcome(const SizeSummary& s) {
  std::string text;
  for (const RunStatus status : all_run_statuses)
    if (const std::uint32_t k = s.count(status); k > 0)
      text += fmt::format("{}{} {}", text.empty() ? "" : ", ", k, to_string(status));
  return text;
}

std::string seconds_field(const SizeSummary& s, double value) {
  return s.finished_runs > 0 ? fmt::format("{:.6f}", value) : "-";
}

}  // namespace

std::string format_summary(std::span<const RunRecord> records, double fit_min_locations) {
  const auto series = group_series(summarize_by_size(records));
  std::size_t compiler_width = 8, family_width = 6, outcome_width = 7;
  for (const SeriesSummary& one : series) {
    compiler_width = std::max(compiler_width, one.compiler.size());
    family_width = std::max(family_width, one.family.size());
    for (const SizeSummary& s : one.sizes)
      outcome_width = std::max(outcome_width, outcome(s).size());
  }
  const auto row = [&](auto compiler, auto family, auto size, auto locations, auto runs,
                       auto result, auto mean, auto min, auto max, auto peak) {
    return fmt::format(
        "{:<{}}  {:<{}}  {:>5}  {:>9}  {:>4}  {:<{}}  {:>12}  {:>12}  {:>12}  {:>8}\n", compiler,
        compiler_width, family, family_width, size, locations, runs, result, outcome_width, mean,
        min, max, peak);
  };
  std::string text = row("compiler", "family", "size", "locations", "runs", "outcome", "mean_s",
                         "min_s", "max_s", "peak_MB");
  for (const SeriesSummary& one : series) {
    for (const SizeSummary& s : one.sizes)
      text += row(s.compiler, s.family, s.size, fmt::format("{:.0f}", s.mean_locations), s.runs,
                  outcome(s), seconds_field(s, s.mean_seconds), seconds_field(s, s.min_seconds),
                  seconds_field(s, s.max_seconds),
                  fmt::format("{:.1f}", static_cast<double>(s.max_peak_rss_kb) / 1024));
    const auto fit = fit_log_log(one.sizes, fit_min_locations);
    if (fit)
      text += fmt::format(
          "{} {}: slope {:.2f} of log10(seconds) against log10(locations) over {} sizes "
          "({:.0f} to {:.0f} locations, R^2 {:.3f})\n",
          one.compiler, one.family, fit->slope, fit->points, fit->from_locations, fit->to_locations,
          fit->r_squared);
    else
      text += fmt::format(
          "{} {}: no slope (fewer than 2 sizes with every run finished and at least {:.0f} "
          "locations)\n",
          one.compiler, one.family, fit_min_locations);
  }
  return text;
}

}  // namespace termes::scaling
