// libFuzzer harness: the map JSON reader (termes-map/1, docs/formats.md "Maps").
// Any input is either read into a well-formed structure and a map of its size, or rejected with
// an InputError that points into the text. A map that was read goes through what `termes
// validate` and `termes render` do with it: the structure check against a fixed structure and
// against its own, the validator, the ASCII picture, and a write/read round trip.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "termes/construction/probability_check.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/render.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

using namespace termes;

namespace {

// docs/examples/developers.txt: what `termes validate STRUCTURE MAP` compares a map file with.
const Structure& fixed_structure() {
  static const Structure s = parse_structure("1 1S 2 2E\n1 1 3 3\n1 1 1 3\n2 1 1 2\n", "fixed.txt");
  return s;
}

// The same edges (conflicts included) and the same probabilities, given on the same edges.
bool same_map(const Structure& s, const Map& a, const Map& b) {
  bool same = a.rows() == b.rows() && a.cols() == b.cols();
  if (!same) return false;
  for_each_adjacent_pair(s, [&](Index u, Index v) {
    same = same && a.points(u, v) == b.points(u, v) && a.points(v, u) == b.points(v, u) &&
           a.is_conflicting(u, v) == b.is_conflicting(u, v);
    same = same && a.has_probability(u, v) == b.has_probability(u, v) &&
           a.has_probability(v, u) == b.has_probability(v, u) &&
           a.probability(u, v) == b.probability(u, v) && a.probability(v, u) == b.probability(v, u);
  });
  return same;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  const std::string file_name = "fuzz.json";
  MapFile file;
  try {
    file = parse_map_json(text, file_name);
  } catch (const InputError& error) {
    fuzz::require_position_in_text(error, text, file_name);
    return 0;
  } catch (const std::exception& e) {
    fuzz::finding(std::string("parse_map_json threw something other than InputError: ") + e.what());
  }
  const Structure& s = file.structure;
  fuzz::require(structure_problem(s).empty(),
                "a map file was read whose structure is not well formed");
  fuzz::require(file.map.rows() == s.rows() && file.map.cols() == s.cols(),
                "the map read has another size than its structure");

  // `termes validate STRUCTURE MAP`: the map file must describe the given structure.
  try {
    require_same_structure(file, s, file_name);
  } catch (const InputError& error) {
    fuzz::finding(std::string("a map file differs from its own structure: ") + error.what());
  }
  try {
    require_same_structure(file, fixed_structure(), file_name);
    fuzz::require(s == fixed_structure(), "require_same_structure accepted another structure");
  } catch (const InputError& error) {
    fuzz::require(error.line() >= 1 && error.column() >= 1, "structure mismatch without LINE:COL");
    fuzz::require(!(s == fixed_structure()), "require_same_structure refused the same structure");
  }

  const ValidationReport report = validate_map(s, file.map);
  (void)report.summary();
  (void)report.lines(3);
  fuzz::require(report.valid() == (report.total() == 0),
                "report.valid() disagrees with its counts");
  // `termes validate` and `termes simulate` check the probabilities of every map they read.
  const ProbabilityReport probabilities = check_probabilities(s, file.map);
  (void)probabilities.summary();
  fuzz::require(probabilities.has_probabilities == file.map.has_probabilities(),
                "check_probabilities disagrees with the map about having probabilities");
  fuzz::require(probabilities.ok() == probabilities.lines().empty(),
                "check_probabilities lists problems it did not count, or the other way round");

  if (s.cell_count() <= 4096) {
    RenderOptions options;
    options.map = &file.map;
    (void)render_ascii(s, options);
  }

  // What the writer makes of it reads back the same.
  try {
    const MapFile again =
        parse_map_json(format_map_json(s, file.map, {{"note", "again"}}), "again.json");
    fuzz::require(again.structure == s, "map JSON round trip changed the structure");
    fuzz::require(same_map(s, file.map, again.map), "map JSON round trip changed the map");
  } catch (const InputError& error) {
    fuzz::finding(std::string("format_map_json wrote text its own reader rejects: ") +
                  error.what());
  }
  return 0;
}
