// `termes-bench --compiler NAME [--family F] [--sizes LIST] [--runs K] [--time-limit S]
//               [--csv FILE]` and `termes-bench --experiment fig4 [--quick] [--shard i/n]`:
// scaling measurements of the compilers (Sec. 7, Fig. 4), one isolated process per run, one CSV
// row per run, then a summary per size and the log-log slope (docs/bench.md,
// docs/bench.md).
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "front_end.hpp"

#include "bfd/registry.hpp"
#include "progress_display.hpp"
#include "progress_line.hpp"
#include "scaling/csv.hpp"
#include "scaling/experiment.hpp"
#include "scaling/isolated_run.hpp"
#include "scaling/ladder.hpp"
#include "scaling/statistics.hpp"
#include "termes/model/input_error.hpp"
#include "test_compilers.hpp"

namespace termes::bench_cli {

namespace {

using front_end::ExitStatus;
// Exit statuses: 0 every run recorded; 1 some run crashed (all others are still recorded), a
// negative answer about the runs rather than an error of the bench; 2 bad usage or input.
constexpr ExitStatus exit_some_run_crashed = ExitStatus::negative_answer;

struct BenchOptions {
  std::vector<std::string> compilers;
  std::vector<std::string> families;
  std::string sizes;
  std::uint64_t max_locations = 1'000'000;
  scaling::BenchSettings settings;
  std::string csv_path;
  std::string experiment;
  bool quick = false;
  std::string shard = "1/1";
  double fit_min_locations = 1000;  // below, fixed costs and scheduler noise dominate
  std::vector<std::string> summarize_paths;
  bool dry_run = false;
  bool quiet = false;
  bool keep_going = false;
  bool with_test_compilers = false;
  std::vector<std::string> parameters;  // --set NAME=VALUE
};

// The compilers the bench can run: the registry's, and the test-only ones when asked for.
class AvailableCompilers {
 public:
  explicit AvailableCompilers(bool with_test_compilers) {
    if (with_test_compilers) test_compilers_ = make_test_compilers();
  }
  std::vector<const Compiler*> registered() const { return builtin_compilers().compilers(); }
  const Compiler* find(const std::string& name) const {
    if (const Compiler* c = builtin_compilers().find(name)) return c;
    for (const auto& c : test_compilers_)
      if (c->name() == name) return c.get();
    return nullptr;
  }
  // "all" is every registered compiler (never the test-only ones).
  std::vector<const Compiler*> select(const std::vector<std::string>& names) const {
    std::vector<const Compiler*> chosen;
    for (const std::string& name : names) {
      if (name == "all") {
        for (const Compiler* c : registered()) chosen.push_back(c);
        continue;
      }
      const Compiler* c = find(name);
      if (!c)
        throw std::invalid_argument(
            fmt::format("--compiler: unknown compiler '{}' (registered: {}; or all)", name,
                        fmt::join(builtin_compilers().names(), ", ")));
      chosen.push_back(c);
    }
    if (chosen.empty())
      throw std::invalid_argument("--compiler: no compiler is registered in this build");
    return chosen;
  }

 private:
  std::vector<std::unique_ptr<Compiler>> test_compilers_;
};

std::vector<Family> select_families(const std::vector<std::string>& names) {
  std::vector<Family> families;
  for (const std::string& name : names) {
    if (name == "all") {
      families.insert(families.end(), std::begin(all_families), std::end(all_families));
      continue;
    }
    const auto family = family_from_string(name);
    if (!family)
      throw std::invalid_argument(fmt::format(
          "--family: unknown family '{}' (expected flat, random-buildable, random-unbuildable, "
          "rafts, terrain, castle or all)",
          name));
    families.push_back(*family);
  }
  return families;
}

std::string registered_list() {
  std::string out;
  for (const Compiler* c : builtin_compilers().compilers())
    out += fmt::format("\n  {:<13} {}", c->name(), c->description());
  return out.empty() ? "\n  (none in this build)" : out;
}

// Where the summary goes: standard output when the CSV goes to a file, otherwise standard error
// (so that `termes-bench ... > runs.csv` leaves a pure CSV).
std::FILE* summary_stream(const BenchOptions& options) {
  return options.csv_path.empty() ? stderr : stdout;
}

ExitStatus summarize_files(const BenchOptions& options) {
  std::vector<scaling::RunRecord> records;
  for (const std::string& path : options.summarize_paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, 0, "cannot open the CSV file for reading");
    auto more = scaling::read_csv(in, path);
    records.insert(records.end(), std::make_move_iterator(more.begin()),
                   std::make_move_iterator(more.end()));
  }
  std::fputs(scaling::format_summary(records, options.fit_min_locations).c_str(), stdout);
  return ExitStatus::ok;
}

// The series this invocation runs, from the experiment preset (if any) and explicit options.
std::vector<scaling::Series> plan_series(const BenchOptions& options, const CLI::App& app,
                                         const AvailableCompilers& available) {
  std::vector<const Compiler*> compilers;
  std::vector<Family> families{Family::flat};
  std::uint64_t max_locations = options.max_locations;
  if (!options.experiment.empty()) {
    const scaling::Experiment experiment = scaling::fig4_experiment(options.quick);
    compilers = available.registered();
    families = experiment.families;
    if (app.count("--max-locations") == 0) max_locations = experiment.max_locations;
  }
  if (!options.compilers.empty()) compilers = available.select(options.compilers);
  if (compilers.empty())
    throw std::invalid_argument(
        options.experiment.empty() ? "--compiler is required: a registered name or all (see --help)"
                                   : "no compiler is registered in this build");
  if (!options.families.empty()) families = select_families(options.families);

  std::vector<std::uint32_t> ladder = scaling::default_ladder(max_locations);
  if (!options.sizes.empty()) {
    ladder = scaling::parse_sizes(options.sizes);
    for (const Family family : families)
      for (const std::uint32_t size : ladder)
        if (const std::string problem = scaling::size_problem(family, size); !problem.empty())
          throw std::invalid_argument("--sizes: " + problem);
  }
  auto series = scaling::make_series(compilers, families, ladder);
  if (series.empty())
    throw std::invalid_argument(fmt::format(
        "no size of the ladder suits the chosen families (--max-locations {} is too small)",
        max_locations));
  const scaling::Shard shard = scaling::parse_shard(options.shard);
  auto part = scaling::select_shard(series, shard);
  if (part.empty() && !options.quiet)
    std::fprintf(stderr, "termes-bench: shard %s has no series (there are %zu); nothing to run\n",
                 options.shard.c_str(), series.size());
  return part;
}

std::size_t planned_run_count(const std::vector<scaling::Series>& plan, std::uint32_t runs) {
  std::size_t count = 0;
  for (const auto& series : plan) count += series.sizes.size() * runs;
  return count;
}

void print_plan(const std::vector<scaling::Series>& plan, const BenchOptions& options) {
  const auto& s = options.settings;
  std::printf("# shard %s: %zu series, at most %zu runs; %u runs per size, time limit %g s\n",
              options.shard.c_str(), plan.size(), planned_run_count(plan, s.runs), s.runs,
              s.time_limit_seconds);
  for (const auto& series : plan)
    std::printf("%s %s: %s\n", series.compiler->name().c_str(), to_string(series.family),
                fmt::format("{}", fmt::join(series.sizes, " ")).c_str());
}

// What happened to a run that did not finish and, if its series stops there, what is skipped.
std::string unfinished_note(const scaling::Series& series, const scaling::RunRecord& record,
                            std::uint32_t runs, bool series_stopped) {
  std::string skipped;
  if (series_stopped) {
    std::vector<std::uint32_t> larger;
    for (const std::uint32_t size : series.sizes)
      if (size > record.size) larger.push_back(size);
    if (record.run + 1 == runs)
      skipped = fmt::format("run {} of size {}", runs, record.size);
    else if (record.run < runs)
      skipped = fmt::format("runs {}-{} of size {}", record.run + 1, runs, record.size);
    if (!larger.empty())
      skipped += fmt::format("{}size{} {}", skipped.empty() ? "" : " and ",
                             larger.size() > 1 ? "s" : "", fmt::join(larger, " "));
  }
  return fmt::format("termes-bench: {} {} size {} run {}: {}{}{}", record.compiler, record.family,
                     record.size, record.run, to_string(record.status),
                     record.note.empty() ? "" : " (" + record.note + ")",
                     skipped.empty() ? "" : "; skipping " + skipped);
}

ExitStatus run_bench(const BenchOptions& options, const std::vector<scaling::Series>& plan) {
  std::ofstream csv_file;
  if (!options.csv_path.empty()) {
    csv_file.open(options.csv_path, std::ios::binary | std::ios::trunc);
    if (!csv_file) throw InputError(options.csv_path, 0, 0, "cannot open the CSV file for writing");
  }
  std::ostream& csv = options.csv_path.empty() ? std::cout : csv_file;
  csv << scaling::csv_header << '\n' << std::flush;

  const auto& settings = options.settings;
  ProgressDisplay progress(!options.quiet && front_end::stderr_is_terminal(),
                           planned_run_count(plan, settings.runs));
  std::vector<scaling::RunRecord> records;
  std::size_t run_number = 0;
  bool some_run_crashed = false;
  for (const scaling::Series& series : plan) {
    bool series_stopped = false;
    for (const std::uint32_t size : series.sizes) {
      for (std::uint32_t run = 1; run <= settings.runs && !series_stopped; ++run) {
        scaling::RunRequest request;
        request.compiler = series.compiler;
        request.family = series.family;
        request.size = size;
        request.run = run;
        request.seed = settings.first_seed + run - 1;
        request.max_height = settings.max_height;
        request.time_limit_seconds = settings.time_limit_seconds;
        request.memory_limit_mb = settings.memory_limit_mb;
        request.warm_up = settings.warm_up;
        request.holes = settings.holes;
        request.exits = settings.exits;
        request.start = settings.start;
        request.bridges = settings.bridges;
        request.parameters = settings.parameters;
        request.explanation_seconds = settings.explanation_seconds;
        progress.start_run(++run_number, request, settings.runs);
        scaling::RunRecord record = scaling::run_isolated(
            request,
            [&](scaling::RunPhase phase, double seconds) { progress.update(phase, seconds); });
        progress.clear();
        csv << scaling::format_csv_row(record) << '\n' << std::flush;
        if (!csv)
          throw InputError(options.csv_path.empty() ? "-" : options.csv_path, 0, 0,
                           "cannot write the CSV");
        if (!scaling::finished(record.status)) {
          series_stopped = !options.keep_going;
          some_run_crashed = some_run_crashed || record.status == scaling::RunStatus::crash;
          if (!options.quiet || record.status == scaling::RunStatus::crash)
            std::fprintf(stderr, "%s\n",
                         unfinished_note(series, record, settings.runs, series_stopped).c_str());
        }
        records.push_back(std::move(record));
      }
      if (series_stopped) break;
    }
  }
  std::fputs(scaling::format_summary(records, options.fit_min_locations).c_str(),
             summary_stream(options));
  return some_run_crashed ? exit_some_run_crashed : ExitStatus::ok;
}

void add_options(CLI::App& app, BenchOptions& options) {
  app.add_option("--compiler", options.compilers,
                 "compiler name(s), comma-separated or repeated; 'all': every registered one")
      ->delimiter(',');
  app.add_option("--family", options.families,
                 "flat, random-buildable, random-unbuildable, rafts, terrain, castle or all "
                 "(default flat)")
      ->delimiter(',');
  app.add_option("--sizes", options.sizes,
                 "grid sides n (n x n cells): a list '3,10,32' or FROM:TO of the default ladder; "
                 "default: the ladder 3 6 10 18 32 56 100 178 316 562 1000 up to "
                 "--max-locations");
  app.add_option("--max-locations", options.max_locations,
                 "largest cell count of the default ladder")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--runs", options.settings.runs,
                 "runs per size; the random families use seeds --seed .. --seed+K-1")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seed", options.settings.first_seed, "seed of the first run")
      ->capture_default_str();
  app.add_option("--max-height", options.settings.max_height,
                 "highest height of the random families")
      ->check(CLI::Range(3, 1'000'000))
      ->capture_default_str();
  app.add_option("--holes", options.settings.holes,
                 "terrain: fraction of locations made holes or moved to make cliffs (0..0.5)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  app.add_option("--exits", options.settings.exits,
                 "exits, where exits can be (as termes generate --exits)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--start",
         [&options](const std::string& name) {
           options.settings.start = *start_placement_from_string(name);
         },
         "where the start goes: corner (default), border or random (as termes generate --start)")
      ->check(CLI::IsMember({"corner", "border", "random"}));
  app.add_option("--bridges", options.settings.bridges,
                 "castle: bridges across the moat (0..3; default: drawn from the seed)")
      ->check(CLI::Range(0, 3));
  app.add_option("--set", options.parameters,
                 "NAME=VALUE: a parameter of the compiler(s), as for termes compile --set; may be "
                 "repeated");
  app.add_option("--explain-seconds", options.settings.explanation_seconds,
                 "sat and exact: seconds for shrinking an unbuildability proof to a set of "
                 "locations (0, the default: measure the decision only)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--time-limit", options.settings.time_limit_seconds,
                 "seconds per run (compilation and validation); a run past it is a 'timeout' and "
                 "ends its series; 0: no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--memory-limit", options.settings.memory_limit_mb,
                 "MiB of address space per run (setrlimit); 0: none")
      ->capture_default_str();
  app.add_flag("!--no-warm-up", options.settings.warm_up,
               "measure each run's compilation cold: no warm-up compilation of the family's "
               "smallest structure first");
  app.add_option("--csv", options.csv_path,
                 "write the CSV here (the summary then goes to standard output instead of "
                 "standard error)");
  app.add_option("--experiment", options.experiment,
                 "fig4: the four families x every registered compiler, 10 to 10^6 locations, "
                 "10 runs, 300 s per run (explicit options override)")
      ->check(CLI::IsMember({"fig4"}));
  app.add_flag("--quick", options.quick,
               "with --experiment: up to 10^5 locations, 3 runs, 3 s per run (minutes)");
  app.add_option("--shard", options.shard,
                 "i/n: run only part i of n (series i, i+n, ...), e.g. from a Slurm job array")
      ->capture_default_str();
  app.add_option("--fit-from", options.fit_min_locations,
                 "fit the slope over sizes with at least this many locations (below about "
                 "10^3, fixed per-run costs and a shared machine's scheduling noise dominate)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--summarize", options.summarize_paths,
                 "print the summary of existing CSV files (e.g. of all shards) and exit")
      ->expected(1, -1);
  app.add_flag("--keep-going", options.keep_going,
               "after a timeout or crash, go on with the series instead of skipping its "
               "remaining runs and larger sizes");
  app.add_flag("--dry-run", options.dry_run, "print the series and sizes to run, run nothing");
  app.add_flag("--quiet", options.quiet,
               "no progress display and no notes about skipped sizes (crashes are still noted)");
  // Hidden (empty group): adds test-stall, test-crash and test-memory for the bench's own tests.
  app.add_flag("--with-test-compilers", options.with_test_compilers)->group("");
  app.footer("Registered compilers:" + registered_list() +
             "\nCSV rows: compiler,family,size,locations,bricks,run,seed,status,seconds,"
             "peak_rss_kb; status map, unbuildable, undecided, timeout or crash (the reason goes "
             "to standard error).\nExit status: 0 done; 1 some run crashed (the others are "
             "recorded); 2 bad usage or input. See docs/bench.md.");
}

void check_combinations(const BenchOptions& options) {
  if (!options.summarize_paths.empty() &&
      (!options.compilers.empty() || !options.experiment.empty()))
    throw std::invalid_argument(
        "--summarize reads existing CSVs; it cannot be combined with "
        "--compiler or --experiment");
  if (options.quick && options.experiment.empty())
    throw std::invalid_argument("--quick needs --experiment fig4");
}

ExitStatus run(const BenchOptions& options, const CLI::App& app) {
  check_combinations(options);
  if (!options.summarize_paths.empty()) return summarize_files(options);
  BenchOptions effective = options;
  effective.settings.parameters = front_end::parse_parameters(options.parameters);
  if (!options.experiment.empty()) {
    const scaling::BenchSettings preset = scaling::fig4_experiment(options.quick).settings;
    if (app.count("--runs") == 0) effective.settings.runs = preset.runs;
    if (app.count("--time-limit") == 0)
      effective.settings.time_limit_seconds = preset.time_limit_seconds;
  }
  const AvailableCompilers available(options.with_test_compilers);
  const auto plan = plan_series(effective, app, available);
  if (options.dry_run) {
    print_plan(plan, effective);
    return ExitStatus::ok;
  }
  return run_bench(effective, plan);
}

}  // namespace

}  // namespace termes::bench_cli

int main(int argc, char** argv) {
  using namespace termes::bench_cli;
  CLI::App app{"termes-bench: scaling measurements of the TERMES compilers (Fig. 4)",
               "termes-bench"};
  termes::front_end::set_common_flags(app, "termes-bench");
  BenchOptions options;
  add_options(app, options);
  if (const auto status = termes::front_end::parse(app, argc, argv))
    return termes::front_end::exit_code(*status);
  return termes::front_end::run<termes::InputError>("termes-bench",
                                                    [&] { return run(options, app); });
}
