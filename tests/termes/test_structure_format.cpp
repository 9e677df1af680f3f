// The structure text format (docs/formats.md, "Structures"): reading, writing, every error path.
#include <catch2/catch.hpp>

#include "termes/io/structure_format.hpp"
#include "termes/model/input_error.hpp"

using namespace termes;

namespace {

// The InputError that parsing `text` throws; fails the test if none is thrown.
InputError parse_error(const std::string& text) {
  try {
    parse_structure(text, "in.txt");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("expected an InputError for:\n" << text);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("the contract's example structure is read cell by cell", "[format]") {
  const Structure s = parse_structure(
      "# comment lines start with '#'; blank lines are ignored\n"
      "1  1S 2  2E\n"
      "1  1  3  3\n"
      "\n"
      ".  1  1  3\n"
      "2  1  1  2\n",
      "example.txt");
  REQUIRE(s.rows() == 4);
  REQUIRE(s.cols() == 4);
  CHECK(s.location_count() == 15);
  CHECK(s.height(s.index(1, 2)) == 3);
  CHECK_FALSE(s.is_location(s.index(2, 0)));
  CHECK(s.start() == s.index(0, 1));
  CHECK(s.exits() == std::vector<Index>{s.index(0, 3)});
  CHECK(s.brick_count() == 1 + 1 + 2 + 2 + 1 + 1 + 3 + 3 + 1 + 1 + 3 + 2 + 1 + 1 + 2);
}

TEST_CASE("separators: spaces, tabs, commas and CRLF line ends", "[format]") {
  const Structure s = parse_structure("1s,2\t3\r\n  # indented comment\r\n4,,5 6e\r\n", "x");
  REQUIRE(s.rows() == 2);
  REQUIRE(s.cols() == 3);
  CHECK(s.height(s.index(1, 2)) == 6);
  CHECK(s.is_start(s.index(0, 0)));
  CHECK(s.is_exit(s.index(1, 2)));
}

TEST_CASE("a UTF-8 byte order mark before the grid is skipped, and columns count after it",
          "[format]") {
  CHECK(parse_structure("\xEF\xBB\xBF"
                        "1S 1E\n",
                        "x") == parse_structure("1S 1E\n", "x"));
  const InputError e = parse_error(
      "\xEF\xBB\xBF"
      "1S x 1E\n");
  CHECK(e.line() == 1);
  CHECK(e.column() == 4);
}

TEST_CASE("short rows are padded with no location, 0 and . are no location", "[format]") {
  const Structure s = parse_structure("1S 1 1 1\n0 1E\n.\n", "x");
  REQUIRE(s.rows() == 3);
  REQUIRE(s.cols() == 4);
  CHECK(s.location_count() == 5);
  CHECK_FALSE(s.is_location(s.index(1, 0)));
  CHECK_FALSE(s.is_location(s.index(1, 3)));
  CHECK_FALSE(s.is_location(s.index(2, 0)));
}

TEST_CASE("multiple exits are all kept", "[format]") {
  const Structure s = parse_structure("1E 1S 1E\n1E 1 1\n", "x");
  CHECK(s.exits().size() == 3);
}

TEST_CASE("format_structure writes what parse_structure reads back equal", "[format]") {
  const std::string text = "12 1S .\n1 999999E 3\n. . 7\n";
  const Structure s = parse_structure(text, "x");
  const std::string written = format_structure(s);
  CHECK(parse_structure(written, "y") == s);
  CHECK(written == "12      1S      .\n1       999999E 3\n.       .       7\n");
}

TEST_CASE("every malformed input is reported as FILE:LINE:COL", "[format][errors]") {
  struct Case {
    const char* text;
    std::size_t line, column;
    const char* fragment;
  };
  const Case cases[] = {
      {"1S 1 x 1E\n", 1, 6, "found 'x'"},
      {"1S 1\n1 2X 1E\n", 2, 3, "found '2X'"},
      {"1S +1 1E\n", 1, 4, "found '+1'"},
      {"1S -1 1E\n", 1, 4, "found '-1'"},
      {"1S 1.5 1E\n", 1, 4, "found '1.5'"},
      {"1S 1SE 1E\n", 1, 4, "found '1SE'"},
      {"1S S 1E\n", 1, 4, "found 'S'"},
      {"1S 1000001 1E\n", 1, 4, "heights go up to 1000000"},
      {"1S 99999999999999999999999 1E\n", 1, 4, "too large"},
      {"0S 1 1E\n", 1, 1, "start must be a location"},
      {"1S 1 .E\n", 1, 6, "found '.E'"},
      {"1S 1 0E\n", 1, 6, "exit must be a location"},
      {"1S 1\n1 1S 1E\n", 2, 3, "second start"},
      {"1 1\n1 1E\n", 2, 1, "expected a start"},
      {"1S 1\n1 1\n", 2, 1, "expected an exit"},
      {"", 1, 1, "at least one grid row"},
      {"# only a comment\n\n", 2, 1, "at least one grid row"},
      {". . .\n", 1, 1, "expected a start"},
  };
  for (const Case& c : cases) {
    INFO("input: " << c.text);
    const InputError e = parse_error(c.text);
    CHECK(e.file() == "in.txt");
    CHECK(e.line() == c.line);
    CHECK(e.column() == c.column);
    CHECK_THAT(e.message(), Catch::Contains(c.fragment));
    CHECK_THAT(std::string(e.what()), Catch::StartsWith("in.txt:" + std::to_string(c.line) + ":" +
                                                        std::to_string(c.column) + ": "));
  }
}

TEST_CASE("a file that cannot be opened is an InputError naming it", "[format][errors]") {
  try {
    read_structure_file("/nonexistent/structure.txt");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "/nonexistent/structure.txt");
    CHECK_THAT(e.message(), Catch::Contains("cannot open"));
  }
}

TEST_CASE("position_of_offset counts lines and columns from 1", "[format]") {
  const std::string text = "ab\ncde\n\nf";
  CHECK(position_of_offset(text, 0).line == 1);
  CHECK(position_of_offset(text, 4).line == 2);
  CHECK(position_of_offset(text, 4).column == 2);
  CHECK(position_of_offset(text, 8).line == 4);
  CHECK(position_of_offset(text, 8).column == 1);
  CHECK(position_of_offset(text, 100).line == 4);
}
