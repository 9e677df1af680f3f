// termes._termes: the pybind11 extension behind the Python package `termes` (docs/python.md).
// A thin layer: every algorithm is the C++ one of termes_core and termes_bfd; this file only
// converts between Python values and the C++ types, releases the GIL around long computations
// and turns C++ errors into Python exceptions.
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <future>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "bfd/registry.hpp"
#include "termes/compilers/compiler.hpp"
#include "termes/construction/optimization.hpp"
#include "termes/construction/probabilities.hpp"
#include "termes/construction/probability_check.hpp"
#include "termes/construction/simulation.hpp"
#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/render.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/input_error.hpp"
#include "termes/model/map.hpp"
#include "termes/model/structure.hpp"
#include "termes/model/validator.hpp"
#include "termes/repair/repair.hpp"

namespace py = pybind11;
using namespace termes;

namespace {

// A map together with the structure it was made for. A C++ Map is only edge states; its
// heights, start and exits live in the Structure, and most of what Python asks of a map
// (traversable edges, pictures, JSON, networkx) needs both, so the Python Map carries a copy.
struct PyMap {
  Structure structure;
  Map map;
  // What optimize() did, if this map came from it.
  struct Optimization {
    std::string method;
    double min_probability = 0;
    double initial_objective = 0;
    double objective = 0;
    std::uint64_t iterations = 0;
    std::uint64_t evaluations = 0;
    double seconds = 0;
    std::string stop_reason;
  };
  std::optional<Optimization> optimization;
};

struct PyResult {
  Structure structure;  // what was compiled, for the picture
  std::string compiler;
  std::string status;
  std::optional<PyMap> map;
  std::string reason;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> highlighted;
  std::vector<Index> highlighted_cells;
  CompileStatistics statistics;
};

// The picture of `termes compile --format svg`: the map if there is one, and the highlighted
// locations with what they mean for this status.
std::string render_result_svg(const PyResult& r) {
  RenderOptions options;
  if (r.map) options.map = &r.map->map;
  options.highlighted = r.highlighted_cells;
  options.highlight_meaning = r.status == "unbuildable"
                                  ? "locations whose conditions conflict (why no map exists)"
                                  : "locations the compiler could not place (where it got stuck)";
  options.title = r.compiler + ": " + r.status;
  return render_svg(r.structure, options);
}

struct PyValidation {
  bool valid = false;
  std::vector<std::string> lines;
  std::string summary;
  std::vector<std::uint64_t> counts;  // per property 0..5
};

struct PyGenerated {
  Structure structure;
  std::optional<PyMap> witness;
  std::string unbuildable_reason;
};

struct PySimulation {
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> outcomes;
  std::vector<std::uint64_t> steps;
  std::vector<std::uint64_t> trips;
  std::vector<std::uint64_t> wasted_trips;
  std::vector<std::uint64_t> bricks_attached;
  std::uint32_t robots = 0;
};

using CellTuple = std::pair<std::int64_t, std::int64_t>;

py::tuple cell_tuple(const Structure& s, Index i) {
  const Cell c = s.cell(i);
  return py::make_tuple(c.row, c.col);
}

// (r, c) from Python to a cell index, refusing cells off the grid with ValueError.
Index index_of(const Structure& s, const CellTuple& cell, const char* what) {
  if (!s.in_grid(cell.first, cell.second))
    throw std::invalid_argument(
        std::string(what) + " (" + std::to_string(cell.first) + "," + std::to_string(cell.second) +
        ") is not on the " + std::to_string(s.rows()) + " x " + std::to_string(s.cols()) + " grid");
  return s.index(static_cast<std::uint32_t>(cell.first), static_cast<std::uint32_t>(cell.second));
}

// Every Sec. 8 computation and the validator assume a well-formed structure and a map of its
// grid size; the C++ functions assert or throw deep inside, Python gets a ValueError up front.
void require_well_formed(const Structure& structure) {
  if (const std::string problem = structure_problem(structure); !problem.empty())
    throw std::invalid_argument("the structure is not well formed: " + problem);
}
void require_same_grid(const Structure& structure, const PyMap& map) {
  if (map.map.rows() != structure.rows() || map.map.cols() != structure.cols())
    throw std::invalid_argument("the map is for a " + std::to_string(map.map.rows()) + " x " +
                                std::to_string(map.map.cols()) + " grid, the structure is " +
                                std::to_string(structure.rows()) + " x " +
                                std::to_string(structure.cols()));
}

Structure structure_from_heights(const py::object& heights_object, std::optional<CellTuple> start,
                                 const std::vector<CellTuple>& exits) {
  // Nested lists too: whatever numpy.asarray makes an array of.
  const py::array heights_in = py::module_::import("numpy").attr("asarray")(heights_object);
  if (heights_in.ndim() != 2)
    throw std::invalid_argument("heights must be a 2-D array, not " +
                                std::to_string(heights_in.ndim()) + "-D");
  const char kind = heights_in.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'b')
    throw std::invalid_argument("heights must be integers (numpy dtype kind '" +
                                std::string(1, kind) + "')");
  const auto heights =
      py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(heights_in);
  const auto rows = heights.shape(0), cols = heights.shape(1);
  if (static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) > 0xFFFFFFFFull)
    throw std::invalid_argument("the grid has more than 2^32 cells");
  Structure s(static_cast<std::uint32_t>(rows), static_cast<std::uint32_t>(cols));
  const auto h = heights.unchecked<2>();
  for (py::ssize_t r = 0; r < rows; ++r)
    for (py::ssize_t c = 0; c < cols; ++c) {
      const std::int64_t value = h(r, c);
      if (value < 0 || value > static_cast<std::int64_t>(max_height))
        throw std::invalid_argument("height " + std::to_string(value) + " at (" +
                                    std::to_string(r) + "," + std::to_string(c) +
                                    ") is not in 0.." + std::to_string(max_height));
      s.set_height(s.index(static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(c)),
                   static_cast<Height>(value));
    }
  // Roles only on locations: set_start and add_exit trust their caller on that.
  const auto location = [&](const CellTuple& cell, const char* what) {
    const Index i = index_of(s, cell, what);
    if (!s.is_location(i))
      throw std::invalid_argument(std::string(what) + " " + format_cell(s, i) +
                                  " has height 0 (not a location)");
    return i;
  };
  for (const CellTuple& e : exits) s.add_exit(location(e, "exit"));
  if (start) {
    const Index i = location(*start, "start");
    if (s.is_exit(i))
      throw std::invalid_argument("the start " + format_cell(s, i) + " is also an exit");
    s.set_start(i);
  }
  return s;
}

py::array_t<std::int64_t> heights_array(const Structure& s) {
  py::array_t<std::int64_t> out(
      {static_cast<py::ssize_t>(s.rows()), static_cast<py::ssize_t>(s.cols())});
  auto h = out.mutable_unchecked<2>();
  for (std::uint32_t r = 0; r < s.rows(); ++r)
    for (std::uint32_t c = 0; c < s.cols(); ++c) h(r, c) = s.height(s.index(r, c));
  return out;
}

// Directed edges of a map in row-major order of their west/north endpoint: (from, to) cell
// indices. A conflicting edge (given both ways in a file) appears in both directions, as in
// the JSON format; an edge without direction does not appear.
std::vector<std::pair<Index, Index>> directed_edges(const PyMap& m) {
  std::vector<std::pair<Index, Index>> edges;
  for_each_adjacent_pair(m.structure, [&](Index a, Index b) {
    if (m.map.is_conflicting(a, b)) {
      edges.emplace_back(a, b);
      edges.emplace_back(b, a);
    } else if (m.map.points(a, b)) {
      edges.emplace_back(a, b);
    } else if (m.map.points(b, a)) {
      edges.emplace_back(b, a);
    }
  });
  return edges;
}

py::array_t<std::int64_t> edges_array(const Structure& s,
                                      const std::vector<std::pair<Index, Index>>& edges) {
  py::array_t<std::int64_t> out({static_cast<py::ssize_t>(edges.size()), py::ssize_t{4}});
  auto e = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Cell from = s.cell(edges[k].first), to = s.cell(edges[k].second);
    const auto row = static_cast<py::ssize_t>(k);
    e(row, 0) = from.row;
    e(row, 1) = from.col;
    e(row, 2) = to.row;
    e(row, 3) = to.col;
  }
  return out;
}

// edges (n, 4), traversable (n,) bool, probability (n,) float with NaN where none is given
// (None if the map has no probabilities): what Map.to_networkx builds its graph from.
py::tuple edge_data(const PyMap& m) {
  const auto edges = directed_edges(m);
  py::array_t<bool> traversable(static_cast<py::ssize_t>(edges.size()));
  auto t = traversable.mutable_unchecked<1>();
  for (std::size_t k = 0; k < edges.size(); ++k)
    t(static_cast<py::ssize_t>(k)) = m.structure.traversable(edges[k].first, edges[k].second);
  py::object probability = py::none();
  if (m.map.has_probabilities()) {
    py::array_t<double> p(static_cast<py::ssize_t>(edges.size()));
    auto pv = p.mutable_unchecked<1>();
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const auto [from, to] = edges[k];
      pv(static_cast<py::ssize_t>(k)) = m.map.has_probability(from, to)
                                            ? m.map.probability(from, to)
                                            : std::numeric_limits<double>::quiet_NaN();
    }
    probability = std::move(p);
  }
  return py::make_tuple(edges_array(m.structure, edges), std::move(traversable), probability);
}

std::string map_json(const PyMap& m) {
  nlohmann::json extra = nlohmann::json::object();
  if (m.optimization) {
    const auto& o = *m.optimization;
    extra["optimizer"] = {{"method", o.method},
                          {"min_probability", o.min_probability},
                          {"uniform_objective", o.initial_objective},
                          {"objective_value", o.objective},
                          {"iterations", o.iterations},
                          {"evaluations", o.evaluations},
                          {"seconds", o.seconds},
                          {"stop", o.stop_reason}};
  }
  return format_map_json(m.structure, m.map, extra);
}

PyMap map_from_file(MapFile file) {
  return PyMap{std::move(file.structure), std::move(file.map), {}};
}

std::string render_map_svg(const PyMap& m) {
  RenderOptions options;
  options.map = &m.map;
  return render_svg(m.structure, options);
}
std::string render_map_ascii(const PyMap& m) {
  RenderOptions options;
  options.map = &m.map;
  return render_ascii(m.structure, options);
}

// Runs `work` on another thread with the GIL released, looking every 50 ms (with the GIL) for a
// pending signal: on Ctrl-C, sets `cancel` (which the C++ code polls), waits for `work` to
// return and raises KeyboardInterrupt. Python runs signal handlers only on its main thread, and
// only between bytecodes, so a long C++ call on the main thread could never be interrupted.
template <typename Work>
auto run_interruptibly(std::atomic<bool>& cancel, Work work) -> decltype(work()) {
  std::packaged_task<decltype(work())()> task(std::move(work));
  auto future = task.get_future();
  std::thread worker(std::move(task));
  // However this function is left, the worker must be done before the locals it uses go.
  struct Joiner {
    std::thread& worker;
    std::atomic<bool>& cancel;
    ~Joiner() {
      if (!worker.joinable()) return;
      cancel = true;
      py::gil_scoped_release release;
      worker.join();
    }
  } joiner{worker, cancel};
  for (;;) {
    {
      py::gil_scoped_release release;
      if (future.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  return future.get();  // rethrows what `work` threw, for pybind11's translation
}

const Compiler& find_compiler(const std::string& name) {
  if (const Compiler* c = builtin_compilers().find(name)) return *c;
  std::string names;
  for (const std::string& n : builtin_compilers().names()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown compiler '" + name + "'; known: " + names);
}

PyResult compile_structure(const Structure& structure, const std::string& compiler_name,
                           double time_limit, std::uint64_t node_limit, std::uint64_t seed,
                           std::map<std::string, std::string, std::less<>> parameters,
                           std::string variable_ordering, std::string value_ordering,
                           double explanation_seconds, std::uint64_t memory_limit_mb) {
  const Compiler& compiler = find_compiler(compiler_name);
  if (time_limit < 0 || !std::isfinite(time_limit))
    throw std::invalid_argument("time_limit must be a non-negative number of seconds");
  // A negative value stands for None: "auto", time in proportion to the decision.
  if (std::isnan(explanation_seconds) || std::isinf(explanation_seconds))
    throw std::invalid_argument(
        "explanation_seconds must be a non-negative number of seconds, or None (auto)");
  std::atomic<bool> cancel{false};
  CompileOptions options;
  options.time_limit_seconds = time_limit;
  options.node_limit = node_limit;
  options.seed = seed;
  options.memory_limit_kb = memory_limit_mb * 1024;
  // The keyword arguments that name a compiler's declared options; run_compiler refuses them
  // where the compiler does not declare them (explanation_seconds, with a default, is passed
  // only where it is declared).
  options.parameters = std::move(parameters);
  if (!variable_ordering.empty())
    options.parameters.emplace("variable-ordering", variable_ordering);
  if (!value_ordering.empty()) options.parameters.emplace("value-ordering", value_ordering);
  if (find_option(compiler, "explain-seconds"))
    options.parameters.emplace("explain-seconds", explanation_seconds < 0
                                                      ? std::string("auto")
                                                      : fmt::format("{}", explanation_seconds));
  options.cancel = &cancel;
  // The structure is copied: the Python object may be changed or freed by another thread while
  // the GIL is released.
  CompileResult result = run_interruptibly(cancel, [&compiler, structure, &options] {
    return run_compiler(compiler, structure, options);
  });
  PyResult out;
  out.structure = structure;
  out.compiler = compiler.name();
  out.status = to_string(result.status);
  if (result.map) out.map = PyMap{structure, std::move(*result.map), {}};
  out.reason = std::move(result.reason);
  for (const Index i : result.highlighted) {
    const Cell c = structure.cell(i);
    out.highlighted.emplace_back(c.row, c.col);
  }
  out.highlighted_cells = std::move(result.highlighted);
  out.statistics = std::move(result.statistics);
  return out;
}

py::dict statistics_dict(const CompileStatistics& s) {
  py::dict d;
  d["seconds"] = s.seconds;
  d["explanation_seconds"] = s.explanation_seconds;
  d["validation_seconds"] = s.validation_seconds;
  d["nodes"] = s.nodes;
  d["failures"] = s.failures;
  d["peak_rss_kb"] = s.peak_rss_kb;
  for (const auto& [name, value] : s.extra) d[py::str(name)] = value;
  return d;
}

struct PyRepair {
  std::string status;  // to_string(RepairStatus)
  std::optional<Structure> structure;
  std::optional<PyMap> map;
  std::vector<py::tuple> changes;  // ((r, c), from, to)
  std::size_t lower_bound = 0;
  bool proved_fewest = false;
  std::string reason;
  CompileStatistics statistics;
};

PyRepair repair(const Structure& structure, std::optional<std::size_t> max_changes,
                const std::string& changes, unsigned max_step, const std::vector<CellTuple>& keep,
                bool allow_remove, bool allow_add, double time_limit) {
  require_well_formed(structure);
  if (time_limit < 0 || !std::isfinite(time_limit))
    throw std::invalid_argument("time_limit must be a non-negative number of seconds");
  if (max_step < 1) throw std::invalid_argument("max_step must be at least 1");
  RepairOptions options;
  options.max_changes = max_changes;
  if (changes == "raise")
    options.direction = HeightChangeDirection::raise;
  else if (changes == "lower")
    options.direction = HeightChangeDirection::lower;
  else if (changes != "any")
    throw std::invalid_argument("changes must be 'raise', 'lower' or 'any', not '" + changes + "'");
  options.max_step = max_step;
  options.allow_remove = allow_remove;
  options.allow_add = allow_add;
  for (const CellTuple& cell : keep) options.keep.push_back(index_of(structure, cell, "kept cell"));
  std::atomic<bool> cancel{false};
  options.limits.time_limit_seconds = time_limit;
  options.limits.cancel = &cancel;
  RepairResult result = run_interruptibly(cancel, [structure, &options] {
    return repair_structure(structure, options, *builtin_compilers().find("exact"));
  });
  PyRepair out;
  out.status = to_string(result.status);
  for (const HeightChange& c : result.changes)
    out.changes.push_back(py::make_tuple(cell_tuple(structure, c.location), c.from, c.to));
  if (result.structure) {
    out.map = PyMap{*result.structure, std::move(*result.map), {}};
    out.structure = std::move(result.structure);
  }
  out.lower_bound = result.lower_bound;
  out.proved_fewest = result.proved_fewest;
  out.reason = std::move(result.reason);
  out.statistics = std::move(result.statistics);
  return out;
}

PyValidation validate(const Structure& structure, const PyMap& map) {
  require_well_formed(structure);
  require_same_grid(structure, map);
  const ValidationReport report = validate_map(structure, map.map);
  return PyValidation{report.valid(), report.lines(), report.summary(),
                      std::vector<std::uint64_t>(report.counts.begin(), report.counts.end())};
}

PyGenerated generate_structure(const std::string& family_name, std::uint32_t size,
                               std::uint64_t seed, Height max_height_bricks, double holes,
                               std::uint32_t exits) {
  const std::optional<Family> family = family_from_string(family_name);
  if (!family) {
    std::string names;
    for (const Family f : all_families)
      names += (names.empty() ? "" : ", ") + std::string(to_string(f));
    throw std::invalid_argument("unknown family '" + family_name + "'; known: " + names);
  }
  GeneratorOptions options;
  options.size = size;
  options.seed = seed;
  options.max_height = max_height_bricks;
  options.holes = holes;
  options.exits = exits;
  GeneratedStructure g = [&] {
    py::gil_scoped_release release;
    return generate(*family, options);
  }();
  PyGenerated out{std::move(g.structure), std::nullopt, std::move(g.unbuildable_reason)};
  if (g.witness) out.witness = PyMap{out.structure, std::move(*g.witness), {}};
  return out;
}

PyMap optimize_map(const Structure& structure, const PyMap& map, const std::string& method,
                   double min_probability, bool height_aware, std::uint64_t max_iterations,
                   double time_limit) {
  require_well_formed(structure);
  require_same_grid(structure, map);
  if (method != "auto" && method != "slsqp" && method != "gradient")
    throw std::invalid_argument("method must be 'auto', 'slsqp' or 'gradient', not '" + method +
                                "'");
  if (time_limit < 0 || !std::isfinite(time_limit))
    throw std::invalid_argument("time_limit must be a non-negative number of seconds");
  if (const ValidationReport report = validate_map(structure, map.map); !report.valid())
    throw std::invalid_argument("not a valid map (" + report.summary() +
                                "): " + report.lines(1).front());
  PyMap out{structure, map.map, {}};
  py::gil_scoped_release release;
  const TransitionGraph graph(structure, map.map);
  const VisitingObjective objective(
      graph, height_aware ? remaining_brick_demand(graph, structure) : unit_demand(graph));
  OptimizationOptions options;
  options.min_probability = min_probability;
  options.time_limit_seconds = time_limit;
  if (max_iterations > 0) options.max_iterations = max_iterations;
  // "auto" as in `termes optimize`: SLSQP while its dense matrices stay small.
  options.method =
      method == "slsqp" || (method == "auto" && free_variable_count(graph) <= slsqp_variable_limit)
          ? OptimizationMethod::slsqp
          : OptimizationMethod::projected_gradient;
  const OptimizationResult result = optimize_transition_probabilities(
      objective, uniform_transition_probabilities(graph), options);
  out.map.clear_probabilities();
  store_transition_probabilities(graph, result.transition, out.map);
  out.optimization = PyMap::Optimization{
      to_string(options.method), min_probability,    result.initial_objective, result.objective,
      result.iterations,         result.evaluations, result.seconds,           result.stop_reason};
  return out;
}

PySimulation simulate(const Structure& structure, const PyMap& map, std::uint32_t robots,
                      std::uint32_t runs, std::uint64_t seed, bool uniform, std::uint64_t max_steps,
                      double time_limit, const std::string& spacing) {
  require_well_formed(structure);
  require_same_grid(structure, map);
  if (robots < 1) throw std::invalid_argument("robots must be at least 1");
  if (time_limit < 0 || !std::isfinite(time_limit))
    throw std::invalid_argument("time_limit must be a non-negative number of seconds");
  SimulationOptions options;
  options.robots = robots;
  options.max_steps = max_steps;
  options.time_limit_seconds = time_limit;
  options.use_map_probabilities = !uniform;
  if (spacing == to_string(SpacingRule::strict))
    options.spacing = SpacingRule::strict;
  else if (spacing != to_string(SpacingRule::yield_to_robots_ahead))
    throw std::invalid_argument("spacing must be 'yield-to-robots-ahead' or 'strict', not '" +
                                spacing + "'");
  // As `termes simulate`: probabilities robots cannot follow are refused, not silently used.
  if (!uniform && map.map.has_probabilities()) {
    const ProbabilityReport report = check_probabilities(structure, map.map);
    if (!report.ok())
      throw std::invalid_argument(report.lines(1).front() + "; " + report.summary() +
                                  " (uniform=True ignores the map's probabilities)");
  }
  PySimulation out;
  out.robots = robots;
  for (std::uint32_t run = 0; run < runs; ++run) {
    options.seed = seed + run;
    const SimulationResult result = [&] {
      py::gil_scoped_release release;
      return simulate_construction(structure, map.map, options);
    }();
    out.seeds.push_back(options.seed);
    out.outcomes.emplace_back(to_string(result.outcome));
    out.steps.push_back(result.steps);
    out.trips.push_back(result.trips);
    out.wasted_trips.push_back(result.wasted_trips);
    out.bricks_attached.push_back(result.bricks_attached);
    // Ctrl-C between runs (a single run has no cancellation flag to set).
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  return out;
}

template <typename T>
py::array_t<std::int64_t> int_array(const std::vector<T>& values) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(values.size()));
  auto v = out.mutable_unchecked<1>();
  for (std::size_t k = 0; k < values.size(); ++k)
    v(static_cast<py::ssize_t>(k)) = static_cast<std::int64_t>(values[k]);
  return out;
}

py::list compiler_list() {
  py::list out;
  for (const Compiler* c : builtin_compilers().compilers()) {
    py::dict parameters;
    for (const CompilerOption& option : c->declared_options())
      parameters[py::str(option.name)] = option_help(option);
    py::dict d;
    d["name"] = c->name();
    d["description"] = c->description();
    d["complete"] = c->is_complete();
    d["parameters"] = parameters;
    d["takes_search_orderings"] = find_option(*c, "variable-ordering") != nullptr;
    out.append(d);
  }
  return out;
}

py::object optional_cell(const Structure& s, Index i) {
  if (i == no_index) return py::none();
  return cell_tuple(s, i);
}

py::list exit_list(const Structure& s) {
  py::list out;
  for (const Index e : s.exits()) out.append(cell_tuple(s, e));
  return out;
}

}  // namespace

PYBIND11_MODULE(_termes, m) {
  m.doc() = "TERMES structures, compilers, maps, probabilities and simulation (C++ core)";
#ifdef TERMES_VERSION
  m.attr("__version__") = TERMES_VERSION;
#endif
  m.attr("default_compiler") = default_compiler_name;
  m.attr("max_height") = max_height;

  // termes.InputError(ValueError): bad input text or files, with where the problem is. Kept in
  // a leaked reference: the translator below may run until the interpreter ends.
  static PyObject* input_error =
      PyErr_NewExceptionWithDoc("termes.InputError",
                                "Malformed structure or map input; file, line and column (from 1; "
                                "line 0: the file as a whole) say where.",
                                PyExc_ValueError, nullptr);
  m.attr("InputError") = py::handle(input_error);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      py::object instance = py::reinterpret_borrow<py::object>(input_error)(e.what());
      instance.attr("file") = e.file();
      instance.attr("line") = e.line();
      instance.attr("column") = e.column();
      instance.attr("message") = e.message();
      PyErr_SetObject(input_error, instance.ptr());
    }
  });

  py::class_<Structure>(m, "Structure",
                        "A grid of target heights with one start and one or more exits.")
      .def_static(
          "from_text",
          [](const std::string& text, const std::string& name) {
            return parse_structure(text, name);
          },
          py::arg("text"), py::arg("name") = "<string>",
          "Parses the structure text format; `name` appears in InputError messages.")
      .def_static(
          "read", [](const std::string& path) { return read_structure_file(path); },
          py::arg("path"), "Reads a structure file.")
      .def_static("from_heights", &structure_from_heights, py::arg("heights"),
                  py::arg("start") = py::none(), py::arg("exits") = std::vector<CellTuple>{},
                  "A structure from a 2-D integer array of heights (0: no location), the start "
                  "(r, c) and the exits [(r, c), ...].")
      .def_property_readonly("heights", &heights_array, "The heights as a new (rows, cols) array.")
      .def_property_readonly(
          "start", [](const Structure& s) { return optional_cell(s, s.start()); })
      .def_property_readonly("exits", &exit_list)
      .def_property_readonly("rows", &Structure::rows)
      .def_property_readonly("cols", &Structure::cols)
      .def_property_readonly("location_count", &Structure::location_count)
      .def_property_readonly("brick_count", &Structure::brick_count)
      .def_property_readonly(
          "problem", [](const Structure& s) { return structure_problem(s); },
          "Why the structure is not well formed (no start, no exit, ...), or ''.")
      .def("to_text", &format_structure, "The structure text format.")
      .def(
          "to_ascii", [](const Structure& s) { return render_ascii(s); })
      .def(
          "_repr_svg_", [](const Structure& s) { return render_svg(s); })
      .def(py::self == py::self)
      .def(
          "__repr__",
          [](const Structure& s) {
            return "<termes.Structure " + std::to_string(s.rows()) + "x" +
                   std::to_string(s.cols()) + ", " + std::to_string(s.location_count()) +
                   " locations, " + std::to_string(s.brick_count()) + " bricks>";
          });

  py::class_<PyMap>(m, "Map", "A map: a direction for every pair of neighbouring locations.")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& name) {
            return map_from_file(parse_map_json(text, name));
          },
          py::arg("text"), py::arg("name") = "<string>",
          "Parses termes-map/1 JSON (with the structure it describes).")
      .def_property_readonly(
          "structure", [](const PyMap& p) { return p.structure; })
      .def_property_readonly(
          "rows", [](const PyMap& p) { return p.map.rows(); })
      .def_property_readonly(
          "cols", [](const PyMap& p) { return p.map.cols(); })
      .def_property_readonly(
          "edges", [](const PyMap& p) { return edges_array(p.structure, directed_edges(p)); },
          "Directed edges as an (n, 4) array of r1, c1, r2, c2.")
      .def_property_readonly(
          "has_probabilities", [](const PyMap& p) { return p.map.has_probabilities(); })
      .def(
          "probability",
          [](const PyMap& p, const CellTuple& from, const CellTuple& to) {
            const Index a = index_of(p.structure, from, "cell"),
                        b = index_of(p.structure, to, "cell");
            const Cell ca = p.structure.cell(a), cb = p.structure.cell(b);
            if ((ca.row > cb.row ? ca.row - cb.row : cb.row - ca.row) +
                    (ca.col > cb.col ? ca.col - cb.col : cb.col - ca.col) !=
                1)
              throw std::invalid_argument("the cells are not neighbours");
            return p.map.probability(a, b);
          },
          py::arg("source"), py::arg("target"),
          "Transition probability of the edge source -> target (0 if none).")
      .def_property_readonly(
          "optimization",
          [](const PyMap& p) -> py::object {
            if (!p.optimization) return py::none();
            const auto& o = *p.optimization;
            py::dict d;
            d["method"] = o.method;
            d["min_probability"] = o.min_probability;
            d["initial_objective"] = o.initial_objective;
            d["objective"] = o.objective;
            d["iterations"] = o.iterations;
            d["evaluations"] = o.evaluations;
            d["seconds"] = o.seconds;
            d["stop_reason"] = o.stop_reason;
            return d;
          },
          "What optimize() did (objective before and after, ...), or None.")
      .def("_edge_data", &edge_data)
      .def("to_json", &map_json, "termes-map/1 JSON, the structure included.")
      .def("to_ascii", &render_map_ascii)
      .def("_repr_svg_", &render_map_svg)
      .def(
          "__eq__", [](const PyMap& a,
                       const PyMap& b) { return a.structure == b.structure && a.map == b.map; })
      .def(
          "__repr__",
          [](const PyMap& p) {
            return "<termes.Map " + std::to_string(p.map.rows()) + "x" +
                   std::to_string(p.map.cols()) + ", " + std::to_string(directed_edges(p).size()) +
                   " edges" + (p.map.has_probabilities() ? ", with probabilities>" : ">");
          });

  m.def(
      "read_map", [](const std::string& path) { return map_from_file(read_map_file(path)); },
      py::arg("path"), "Reads a termes-map/1 JSON file.");

  py::class_<PyResult>(m, "Result", "What a compiler returned.")
      .def_readonly("compiler", &PyResult::compiler)
      .def_readonly("status", &PyResult::status, "'map', 'unbuildable' or 'undecided'")
      .def_readonly("map", &PyResult::map, "The map (validated), or None.")
      .def_readonly("reason", &PyResult::reason)
      .def_readonly("highlighted", &PyResult::highlighted,
                    "Locations a picture should mark, e.g. where a compiler got stuck.")
      .def_property_readonly("stats",
                             [](const PyResult& r) { return statistics_dict(r.statistics); })
      .def("_repr_svg_", &render_result_svg)
      .def("__repr__", [](const PyResult& r) {
        return "<termes.Result " + r.compiler + ": " + r.status + ">";
      });

  m.def("_compile", &compile_structure, py::arg("structure"), py::arg("compiler"),
        py::arg("time_limit"), py::arg("node_limit"), py::arg("seed"), py::arg("parameters"),
        py::arg("variable_ordering"), py::arg("value_ordering"), py::arg("explanation_seconds"),
        py::arg("memory_limit_mb"));

  py::class_<PyRepair>(m, "Repair", "What repair() returned.")
      .def_readonly("status", &PyRepair::status,
                    "'repaired', 'none-within-limit' (proved) or 'undecided' (time limit)")
      .def_readonly("structure", &PyRepair::structure, "The repaired structure, or None.")
      .def_readonly("map", &PyRepair::map, "A valid map of the repaired structure, or None.")
      .def_readonly("changes", &PyRepair::changes,
                    "((r, c), old height, new height) per changed location, in index order")
      .def_readonly("lower_bound", &PyRepair::lower_bound,
                    "No repair with fewer changes exists (proved).")
      .def_readonly("proved_fewest", &PyRepair::proved_fewest,
                    "'repaired': whether no repair with fewer changes exists; False when "
                    "time_limit ended the search with this repair in hand")
      .def_readonly("reason", &PyRepair::reason)
      .def_property_readonly("stats",
                             [](const PyRepair& r) { return statistics_dict(r.statistics); })
      .def("__repr__", [](const PyRepair& r) {
        return "<termes.Repair " + r.status + ", " + std::to_string(r.changes.size()) + " changes>";
      });
  m.def("repair", &repair, py::arg("structure"), py::arg("max_changes") = py::none(),
        py::arg("changes") = "any", py::arg("max_step") = RepairOptions{}.max_step,
        py::arg("keep") = std::vector<CellTuple>{}, py::arg("allow_remove") = false,
        py::arg("allow_add") = false, py::arg("time_limit") = 0.0,
        "The buildable structure with the fewest changed locations (docs/guide.md, 'termes "
        "repair'); with allow_remove a change may also remove a location (new height 0), with "
        "allow_add make a hole beside a location a location. At time_limit the best repair "
        "found so far is returned with proved_fewest False. Every repaired structure is "
        "checked by exact and the validator.");

  py::class_<PyValidation>(m, "Validation", "The validator's report; unpacks as (valid, lines).")
      .def_readonly("valid", &PyValidation::valid)
      .def_readonly("lines", &PyValidation::lines, "'property N at (r,c): ...' per violation")
      .def_readonly("summary", &PyValidation::summary)
      .def_readonly("counts", &PyValidation::counts, "violations per property 0..5")
      .def("__bool__", [](const PyValidation& v) { return v.valid; })
      .def("__iter__",
           [](const PyValidation& v) { return py::iter(py::make_tuple(v.valid, v.lines)); })
      .def("__repr__",
           [](const PyValidation& v) { return "<termes.Validation " + v.summary + ">"; });
  m.def("validate", &validate, py::arg("structure"), py::arg("map"),
        "Checks every property of a valid map (docs/formats.md).");

  py::class_<PyGenerated>(m, "Generated", "A generated structure; unpacks as (structure, witness).")
      .def_readonly("structure", &PyGenerated::structure)
      .def_readonly("witness", &PyGenerated::witness, "A valid map (buildable families), or None.")
      .def_readonly("unbuildable_reason", &PyGenerated::unbuildable_reason)
      .def("__iter__",
           [](const PyGenerated& g) { return py::iter(py::make_tuple(g.structure, g.witness)); });
  m.def("generate", &generate_structure, py::arg("family"), py::arg("size"), py::arg("seed") = 1,
        py::arg("max_height") = GeneratorOptions{}.max_height,
        py::arg("holes") = GeneratorOptions{}.holes, py::arg("exits") = GeneratorOptions{}.exits,
        "A structure of a family: flat, random-buildable, random-unbuildable, rafts, terrain.");

  m.def("optimize", &optimize_map, py::arg("structure"), py::arg("map"), py::arg("method") = "auto",
        py::arg("min_probability") = 0.01, py::arg("height_aware") = false,
        py::arg("max_iterations") = 0, py::arg("time_limit") = 0.0,
        "A copy of the (valid) map with transition probabilities optimised as in Sec. 8.");

  py::class_<PySimulation>(m, "Simulation", "Simulated constructions, one entry per run.")
      .def_property_readonly("steps", [](const PySimulation& s) { return int_array(s.steps); })
      .def_property_readonly("trips", [](const PySimulation& s) { return int_array(s.trips); })
      .def_property_readonly("wasted_trips",
                             [](const PySimulation& s) { return int_array(s.wasted_trips); })
      .def_property_readonly("bricks_attached",
                             [](const PySimulation& s) { return int_array(s.bricks_attached); })
      .def_property_readonly("seeds", [](const PySimulation& s) { return int_array(s.seeds); })
      .def_readonly("outcomes", &PySimulation::outcomes,
                    "'completed', 'deadlock', 'step-limit' or 'time-limit' per run")
      .def_readonly("robots", &PySimulation::robots)
      .def_property_readonly("completed",
                             [](const PySimulation& s) {
                               for (const std::string& o : s.outcomes)
                                 if (o != to_string(SimulationOutcome::completed)) return false;
                               return true;
                             })
      .def("__repr__", [](const PySimulation& s) {
        return "<termes.Simulation " + std::to_string(s.outcomes.size()) + " runs, " +
               std::to_string(s.robots) + " robots>";
      });
  m.def("simulate", &simulate, py::arg("structure"), py::arg("map"), py::arg("robots") = 5,
        py::arg("runs") = 1, py::arg("seed") = 1, py::arg("uniform") = false,
        py::arg("max_steps") = SimulationOptions{}.max_steps, py::arg("time_limit") = 0.0,
        py::arg("spacing") = to_string(SpacingRule::yield_to_robots_ahead),
        "Simulates robots building the structure along the map; run k uses seed + k.");

  m.def("compilers", &compiler_list, "The registered compilers, the default first.");
}
