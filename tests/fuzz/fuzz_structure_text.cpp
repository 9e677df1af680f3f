// libFuzzer harness: the structure text reader (docs/formats.md, "Structures").
// Any input is either read into a well-formed structure that survives a write/read round trip,
// or rejected with an InputError that points into the text. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "fuzz_support.hpp"
#include "termes/io/render.hpp"
#include "termes/io/structure_format.hpp"

using namespace termes;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  const std::string file_name = "fuzz.txt";
  Structure structure;
  try {
    structure = parse_structure(text, file_name);
  } catch (const InputError& error) {
    fuzz::require_position_in_text(error, text, file_name);
    return 0;
  } catch (const std::exception& e) {
    fuzz::finding(std::string("parse_structure threw something other than InputError: ") +
                  e.what());
  }
  fuzz::require(structure_problem(structure).empty(),
                "a structure was read that is not well formed");
  fuzz::require(
      structure.cell_count() == static_cast<std::size_t>(structure.rows()) * structure.cols(),
      "cell count differs from rows x cols");
  // What the writer makes of it reads back equal.
  try {
    const Structure again = parse_structure(format_structure(structure), "again.txt");
    fuzz::require(again == structure, "format_structure/parse_structure round trip changed it");
  } catch (const InputError& error) {
    fuzz::finding(std::string("format_structure wrote text its own reader rejects: ") +
                  error.what());
  }
  // Every command draws what it read; the picture must not trip over any structure. Huge grids
  // (a long line of dots) are read fine but are not worth drawing on every run.
  if (structure.cell_count() <= 4096) (void)render_ascii(structure);
  return 0;
}
