// Malformed input never crashes a reader: random mutations of valid structure files and map files
// are either read or rejected with an InputError that names a position.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "termes/generators/generators.hpp"
#include "termes/io/map_json.hpp"
#include "termes/io/structure_format.hpp"
#include "termes/model/input_error.hpp"
#include "termes/model/random.hpp"

using namespace termes;

namespace {

// Deletes, duplicates, replaces or inserts a few characters, favouring the format's own
// alphabet so that the mutants stay close to valid input.
std::string mutate(const std::string& text, Random& random) {
  static const std::string alphabet = "0123456789SsEe.,[]{}\":- \n\t#x";
  std::string out = text;
  const int edits = 1 + static_cast<int>(random.below(4));
  for (int k = 0; k < edits && !out.empty(); ++k) {
    const std::size_t at = random.below(out.size());
    const char ch = alphabet[random.below(alphabet.size())];
    switch (random.below(4)) {
      case 0:
        out.erase(at, 1 + random.below(3));
        break;
      case 1:
        out.insert(at, out.substr(at, 1 + random.below(8)));
        break;
      case 2:
        out[at] = ch;
        break;
      default:
        out.insert(at, 1, ch);
        break;
    }
  }
  return out;
}

// The committed seed inputs of a libFuzzer harness (tests/fuzz/corpus/NAME), sorted by name.
std::vector<std::filesystem::path> fuzz_corpus(const std::string& harness) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(TERMES_SOURCE_DIR "/tests/fuzz/corpus/" + harness))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("mutated structure files are read or rejected with a position, never a crash",
          "[robustness]") {
  Random random(11);
  const std::string valid =
      format_structure(generate(Family::random_buildable, {6, 3, 12}).structure);
  int rejected = 0;
  for (int round = 0; round < 20000; ++round) {
    const std::string text = mutate(valid, random);
    try {
      const Structure s = parse_structure(text, "m.txt");
      CHECK(structure_problem(s).empty());
    } catch (const InputError& e) {
      ++rejected;
      CHECK(e.line() >= 1);
      CHECK(e.column() >= 1);
    }
  }
  CHECK(rejected > 1000);
}

TEST_CASE("mutated map files are read or rejected with a position, never a crash", "[robustness]") {
  Random random(12);
  const GeneratedStructure g = generate(Family::random_buildable, {4, 2, 7});
  Map map = *g.witness;
  for_each_adjacent_pair(g.structure, [&](Index a, Index b) {
    if (g.structure.traversable(a, b))
      map.points(a, b) ? map.set_probability(a, b, 0.5) : map.set_probability(b, a, 0.5);
  });
  const std::string valid = format_map_json(g.structure, map, {{"compiler", "test"}});
  int rejected = 0;
  for (int round = 0; round < 20000; ++round) {
    const std::string text = mutate(valid, random);
    try {
      const MapFile file = parse_map_json(text, "m.json");
      CHECK(structure_problem(file.structure).empty());
    } catch (const InputError& e) {
      ++rejected;
      CHECK(e.line() >= 1);
      CHECK(e.column() >= 1);
    }
  }
  CHECK(rejected > 1000);
}

// The fuzz harnesses (tests/fuzz) run only in the clang build; their committed corpus, which
// holds the inputs of past findings, is replayed through the readers here in every build.
TEST_CASE("the committed fuzz corpus of the readers is read or rejected with a position",
          "[robustness][fuzz]") {
  int read = 0, rejected = 0;
  for (const std::string harness : {"structure_text", "map_json", "probabilities"})
    for (const auto& path : fuzz_corpus(harness)) {
      INFO(path.string());
      const std::string text = read_text_file(path.string());
      try {
        const Structure s = harness == "structure_text"
                                ? parse_structure(text, "corpus.txt")
                                : parse_map_json(text, "corpus.json").structure;
        CHECK(structure_problem(s).empty());
        ++read;
      } catch (const InputError& e) {
        ++rejected;
        CHECK(e.line() >= 1);
        CHECK(e.column() >= 1);
      }
    }
  CHECK(read > 10);
  CHECK(rejected > 10);
}
