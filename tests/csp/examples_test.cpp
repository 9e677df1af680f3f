// The example models of csp-examples: known solution counts and input errors.

#include <catch2/catch.hpp>

#include <stdexcept>

#include "example_models.hpp"
#include "test_support.hpp"

TEST_CASE("graph colouring: Australia has 18 3-colourings, Petersen 120", "[csp][examples]") {
  for (const csp_test::Configuration& configuration : csp_test::all_configurations(true)) {
    INFO(configuration.describe());
    csp::Model australia = csp_examples::make_colouring_model(csp_examples::australia_graph(), 3);
    CHECK(csp::count_solutions(australia, configuration.options()).statistics.solutions == 18);
    csp::Model petersen = csp_examples::make_colouring_model(csp_examples::petersen_graph(), 3);
    CHECK(csp::count_solutions(petersen, configuration.options()).statistics.solutions == 120);
    csp::Model two_colours = csp_examples::make_colouring_model(csp_examples::petersen_graph(), 2);
    CHECK(csp::count_solutions(two_colours, configuration.options()).statistics.solutions == 0);
  }
}

TEST_CASE("graph colouring: a DIMACS graph, and its input errors", "[csp][examples]") {
  const csp_examples::Graph triangle = csp_examples::parse_dimacs_graph(
      "c a triangle\np edge 3 3\ne 1 2\ne 2 3\n\ne 1 3\n", "triangle.col");
  REQUIRE(triangle.edges.size() == 3);
  csp::Model model = csp_examples::make_colouring_model(triangle, 3);
  CHECK(csp::count_solutions(model).statistics.solutions == 6);

  CHECK_THROWS_WITH(csp_examples::parse_dimacs_graph("p edge 3 1\ne 1 4\n", "g.col"),
                    Catch::StartsWith("g.col:2:") && Catch::Contains("1..3"));
  CHECK_THROWS_WITH(csp_examples::parse_dimacs_graph("e 1 2\n", "g.col"),
                    Catch::StartsWith("g.col:1:"));
  CHECK_THROWS_WITH(csp_examples::parse_dimacs_graph("p edge x 1\n", "g.col"),
                    Catch::Contains("'x'"));
  CHECK_THROWS_AS(csp_examples::parse_dimacs_graph("c nothing\n", "g.col"), std::invalid_argument);
}

TEST_CASE("sudoku: the bundled puzzles have unique solutions", "[csp][examples]") {
  const std::string wikipedia_solution =
      "534678912672195348198342567859761423426853791713924856961537284287419635345286179";
  for (const auto& [name, text] : csp_examples::bundled_sudokus()) {
    INFO(name);
    const csp_examples::SudokuGrid grid = csp_examples::parse_sudoku(text, name);
    csp::Model model = csp_examples::make_sudoku_model(grid);
    REQUIRE(model.binary_constraints().size() == 810);
    for (const csp::Propagation propagation :
         {csp::Propagation::forward_checking, csp::Propagation::arc_consistency}) {
      csp::SolveOptions options;
      options.propagation = propagation;
      const csp::SolveResult result = csp::find_all(model, options);
      REQUIRE(result.statistics.solutions == 1);
      const csp::Solution& cells = result.solutions[0];
      for (std::size_t cell = 0; cell < 81; ++cell)
        if (grid[cell] != 0) CHECK(cells[cell] == grid[cell]);
      if (name == "wikipedia") {
        std::string digits;
        for (const csp::Value v : cells) digits += static_cast<char>('0' + v);
        CHECK(digits == wikipedia_solution);
      }
    }
  }
}

TEST_CASE("sudoku: input errors name the line and column", "[csp][examples]") {
  CHECK_THROWS_WITH(csp_examples::parse_sudoku("123\n45x", "p.txt"),
                    Catch::StartsWith("p.txt:2:3:") && Catch::Contains("'x'"));
  CHECK_THROWS_WITH(csp_examples::parse_sudoku("123", "p.txt"),
                    Catch::Contains("found 3 cells, expected exactly 81"));
  CHECK_THROWS_WITH(csp_examples::parse_sudoku(std::string(82, '.'), "p.txt"),
                    Catch::Contains("more than 81"));
  const csp_examples::SudokuGrid grid = csp_examples::parse_sudoku(
      "# comment\n" + std::string(40, '.') + " | " + std::string(41, '0') + "\n", "p.txt");
  CHECK(std::count(grid.begin(), grid.end(), 0) == 81);
}
