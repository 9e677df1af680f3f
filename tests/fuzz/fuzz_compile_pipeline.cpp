// libFuzzer harness: every registered compiler on small structures, through run_compiler (the
// one interface of the CLI, the bench and the tests).
//
// The bytes are decoded into a structure of at most 4 x 4 locations with heights 0..4, a start
// and one or two exits, plus the compilers' parameters (see decode_structure and
// parameters_for). Findings:
//  - a compiler throws (run_compiler throws std::logic_error for an invalid map, and for an
//    incomplete compiler that claims "unbuildable"), or a sanitizer reports something;
//  - a returned map fails the shared validator;
//  - two complete compilers decide differently (one finds a map, the other proves none exists);
//  - an incomplete (BFD) compiler finds a map where a complete compiler proved there is none;
//  - a highlighted location lies outside the grid, or a picture of the result fails.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bfd/registry.hpp"
#include "fuzz_support.hpp"
#include "termes/compilers/compiler.hpp"
#include "termes/compilers/csp_models/map_csp.hpp"
#include "termes/io/render.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/validator.hpp"

using namespace termes;

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  // The next byte, 0 once the input is used up.
  std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// Byte 0: rows 1..4 and columns 1..4 (low and high nibble); then one byte per cell (height =
// byte % 5); then the start cell, the number of exits (1 or 2) and the exit cells (byte % cells).
// A start or exit on a cell without a location gets height 1; an exit on the start is dropped.
std::optional<Structure> decode_structure(Bytes& bytes) {
  const std::uint8_t size = bytes.next();
  const std::uint32_t rows = 1 + (size & 3u), cols = 1 + ((size >> 4) & 3u);
  const std::uint32_t cells = rows * cols;
  if (cells < 2) return std::nullopt;
  Structure s(rows, cols);
  for (Index i = 0; i < cells; ++i) s.set_height(i, bytes.next() % 5);
  const Index start = bytes.next() % cells;
  if (!s.is_location(start)) s.set_height(start, 1);
  s.set_start(start);
  const int exit_count = 1 + bytes.next() % 2;
  for (int k = 0; k < exit_count; ++k) {
    const Index e = bytes.next() % cells;
    if (e == start) continue;
    if (!s.is_location(e)) s.set_height(e, 1);
    s.add_exit(e);
  }
  if (!structure_problem(s).empty()) return std::nullopt;
  return s;
}

// Two bytes choose the compiler parameters: each known parameter a value from its documented
// list (sat_options() in termes/src/compilers/exact/sat_compiler.cpp, acyclicity_check_names,
// the CSP orderings), only for the compilers that declare it.
struct ParameterChoice {
  std::uint16_t bits = 0;
  std::string_view pick(unsigned shift, std::initializer_list<std::string_view> values) const {
    const unsigned count = static_cast<unsigned>(values.size());
    return values.begin()[((bits >> shift) & 3u) % count];
  }
};

CompileOptions options_for(const Compiler& compiler, const ParameterChoice& choice) {
  CompileOptions options;
  options.time_limit_seconds = 5;
  options.node_limit = 200'000;
  options.seed = 1 + (choice.bits >> 14);
  for (const CompilerOption& option : compiler.declared_options()) {
    const std::string& name = option.name;
    std::string_view value;
    if (name == "phases")
      value = choice.pick(0, {"away-from-start", "hints", "none"});
    else if (name == "implied")
      value = choice.pick(2, {"switches", "both-ways", "none"});
    else if (name == "blocks")
      value = choice.pick(4, {"off", "on"});
    else if (name == "configuration")
      value = choice.pick(6, {"default", "plain", "sat", "unsat"});
    else if (name == "acyclicity")
      value = choice.pick(8, {acyclicity_check_names[0], acyclicity_check_names[1]});
    else if (name == "rectangles")  // the bits of acyclicity: no compiler declares both
      value = choice.pick(8, {"at-once", "deferred", "off"});
    else if (name == "variable-ordering")
      value = csp_variable_ordering_names[(choice.bits >> 10) & 3u];
    else if (name == "value-ordering")
      value = csp_value_ordering_names[(choice.bits >> 12) & 3u];
    else if (name == "explain-seconds")
      value = "0.5";
    if (!value.empty()) options.parameters.emplace(name, std::string(value));
  }
  return options;
}

std::string describe(const Structure& s, const Compiler& c, const CompileResult& r) {
  return c.name() + " says " + to_string(r.status) + " on\n" + format_structure(s) + r.reason;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes bytes(data, size);
  const std::optional<Structure> decoded = decode_structure(bytes);
  if (!decoded) return 0;
  const Structure& s = *decoded;
  ParameterChoice choice;
  choice.bits = static_cast<std::uint16_t>(bytes.next() | (bytes.next() << 8));

  const Compiler* found_map = nullptr;    // some compiler that returned a map
  const Compiler* proved_none = nullptr;  // some complete compiler that proved none exists
  std::string found_map_text, proved_none_text;
  for (const Compiler* compiler : builtin_compilers().compilers()) {
    CompileResult result;
    try {
      result = run_compiler(*compiler, s, options_for(*compiler, choice));
    } catch (const std::exception& e) {
      fuzz::finding(compiler->name() + " threw: " + e.what() + "\non\n" + format_structure(s));
    }
    for (const Index i : result.highlighted)
      fuzz::require(i < s.cell_count(), compiler->name() + " highlighted a cell outside the grid");
    RenderOptions picture;
    picture.highlighted = result.highlighted;
    if (result.status == CompileStatus::map) {
      fuzz::require(result.map.has_value(), compiler->name() + " said map but gave none");
      fuzz::require(validate_map(s, *result.map).valid(),
                    compiler->name() + " returned an invalid map");
      picture.map = &*result.map;
      found_map = compiler;
      found_map_text = describe(s, *compiler, result);
    } else if (result.status == CompileStatus::unbuildable) {
      fuzz::require(compiler->is_complete(),
                    compiler->name() + " is incomplete but said unbuildable");
      fuzz::require(!result.reason.empty(),
                    compiler->name() + " said unbuildable without a reason");
      proved_none = compiler;
      proved_none_text = describe(s, *compiler, result);
    }
    (void)render_ascii(s, picture);
    (void)render_svg(s, picture);
    if (found_map && proved_none)
      fuzz::finding("compilers disagree:\n" + found_map_text + "\n---\n" + proved_none_text);
  }
  return 0;
}
