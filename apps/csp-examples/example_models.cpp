#include "example_models.hpp"

#include <charconv>
#include <stdexcept>

namespace csp_examples {

csp::Model make_queens_model(int n) {
  if (n < 1)
    throw std::invalid_argument("N-Queens: N must be at least 1, got " + std::to_string(n));
  csp::Model model;
  const std::vector<csp::Variable> rows =
      model.add_variables("q", static_cast<std::size_t>(n), 0, n - 1);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const int distance = j - i;
      const csp::Variable a = rows[static_cast<std::size_t>(i)];
      const csp::Variable b = rows[static_cast<std::size_t>(j)];
      model.add_binary(
          a, b, [](csp::Value x, csp::Value y) { return x != y; }, "column");
      model.add_binary(
          a, b, [distance](csp::Value x, csp::Value y) { return x != y + distance; }, "diagonal");
      model.add_binary(
          a, b, [distance](csp::Value x, csp::Value y) { return x != y - distance; },
          "anti-diagonal");
    }
  }
  return model;
}

Graph australia_graph() {
  // WA, NT, SA, Q, NSW, V, T (Russell & Norvig, AIMA Fig. 6.1).
  return {"australia",
          {"WA", "NT", "SA", "Q", "NSW", "V", "T"},
          {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}, {2, 4}, {2, 5}, {3, 4}, {4, 5}}};
}

Graph petersen_graph() {
  Graph graph{"petersen", {}, {}};
  for (std::uint32_t i = 0; i < 10; ++i)
    graph.vertex_names.push_back((i < 5 ? "outer" : "inner") + std::to_string(i % 5));
  for (std::uint32_t i = 0; i < 5; ++i) {
    graph.edges.emplace_back(i, (i + 1) % 5);          // outer 5-cycle
    graph.edges.emplace_back(i, i + 5);                // spokes
    graph.edges.emplace_back(5 + i, 5 + (i + 2) % 5);  // inner pentagram
  }
  return graph;
}

namespace {

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t position = 0;
  while (position < line.size()) {
    const std::size_t start = line.find_first_not_of(" \t\r", position);
    if (start == std::string_view::npos) break;
    const std::size_t end = std::min(line.find_first_of(" \t\r", start), line.size());
    words.push_back(line.substr(start, end - start));
    position = end;
  }
  return words;
}

std::uint64_t parse_count(std::string_view word, const std::string& where, const char* what) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc{} || end != word.data() + word.size())
    throw std::invalid_argument(where + ": expected " + what + ", got '" + std::string(word) + "'");
  return value;
}

}  // namespace

Graph parse_dimacs_graph(std::string_view text, const std::string& source) {
  Graph graph{source, {}, {}};
  bool seen_problem_line = false;
  std::size_t line_number = 0;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const std::string_view line = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    ++line_number;
    const std::string where = source + ":" + std::to_string(line_number);
    const std::vector<std::string_view> words = split_words(line);
    if (words.empty() || words[0] == "c") continue;
    if (words[0] == "p") {
      if (seen_problem_line || words.size() != 4 || words[1] != "edge")
        throw std::invalid_argument(where + ": expected one problem line 'p edge VERTICES EDGES'");
      const std::uint64_t vertices = parse_count(words[2], where, "a vertex count");
      if (vertices == 0 || vertices > 1'000'000)
        throw std::invalid_argument(where + ": the vertex count must be in 1..1000000");
      for (std::uint64_t v = 1; v <= vertices; ++v) graph.vertex_names.push_back(std::to_string(v));
      seen_problem_line = true;
    } else if (words[0] == "e") {
      if (!seen_problem_line || words.size() != 3)
        throw std::invalid_argument(where + ": expected 'e U V' after the 'p edge' line");
      const std::uint64_t u = parse_count(words[1], where, "a vertex number");
      const std::uint64_t v = parse_count(words[2], where, "a vertex number");
      const std::size_t count = graph.vertex_names.size();
      if (u < 1 || v < 1 || u > count || v > count || u == v) {
        throw std::invalid_argument(where + ": edge " + std::to_string(u) + "-" +
                                    std::to_string(v) + " must join two different vertices in 1.." +
                                    std::to_string(count));
      }
      graph.edges.emplace_back(static_cast<std::uint32_t>(u - 1),
                               static_cast<std::uint32_t>(v - 1));
    } else {
      throw std::invalid_argument(where + ": expected a line starting with 'c', 'p' or 'e', got '" +
                                  std::string(words[0]) + "'");
    }
  }
  if (!seen_problem_line) throw std::invalid_argument(source + ": no 'p edge VERTICES EDGES' line");
  return graph;
}

csp::Model make_colouring_model(const Graph& graph, int colours) {
  if (colours < 1 || colours > 1'000'000) {
    throw std::invalid_argument(
        "graph colouring: the number of colours must be in 1..1000000, got " +
        std::to_string(colours));
  }
  csp::Model model;
  for (const std::string& name : graph.vertex_names) model.add_variable(name, 0, colours - 1);
  for (const auto& [u, v] : graph.edges) {
    model.add_binary(
        csp::Variable{u}, csp::Variable{v}, [](csp::Value a, csp::Value b) { return a != b; },
        graph.vertex_names[u] + "!=" + graph.vertex_names[v]);
  }
  return model;
}

SudokuGrid parse_sudoku(std::string_view text, const std::string& source) {
  SudokuGrid grid{};
  std::size_t cells = 0;
  std::size_t line = 1;
  std::size_t column = 0;
  bool in_comment = false;
  for (const char c : text) {
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      in_comment = false;
      continue;
    }
    if (in_comment || c == ' ' || c == '\t' || c == '\r' || c == '|' || c == '-' || c == '+')
      continue;
    if (c == '#') {
      in_comment = true;
      continue;
    }
    const bool empty = c == '.' || c == '0' || c == '_';
    if (!empty && (c < '1' || c > '9')) {
      throw std::invalid_argument(source + ":" + std::to_string(line) + ":" +
                                  std::to_string(column) + ": unexpected character '" +
                                  std::string(1, c) +
                                  "' (expected a digit 1-9, or '.', '0', '_' for an empty cell)");
    }
    if (cells == grid.size()) {
      throw std::invalid_argument(source + ":" + std::to_string(line) + ":" +
                                  std::to_string(column) +
                                  ": more than 81 cells (expected exactly 81)");
    }
    grid[cells++] = empty ? 0 : c - '0';
  }
  if (cells != grid.size()) {
    throw std::invalid_argument(source + ": found " + std::to_string(cells) +
                                " cells, expected exactly 81");
  }
  return grid;
}

std::vector<std::pair<std::string, std::string>> bundled_sudokus() {
  return {
      // The example puzzle of the Wikipedia article "Sudoku".
      {"wikipedia",
       "53..7....\n6..195...\n.98....6.\n8...6...3\n4..8.3..1\n"
       "7...2...6\n.6....28.\n...419..5\n....8..79\n"},
      // "AI Escargot" (Arto Inkala, 2006), a puzzle made to be hard for human solvers.
      {"escargot",
       "1....7.9.\n.3..2...8\n..96..5..\n..53..9..\n.1..8...2\n"
       "6....4...\n3......1.\n.4......7\n..7...3..\n"},
  };
}

csp::Model make_sudoku_model(const SudokuGrid& grid) {
  csp::Model model;
  for (int cell = 0; cell < 81; ++cell) {
    std::string name = "r";  // r1c1 .. r9c9 (built step by step: GCC 12 warns on a + chain)
    name += std::to_string(cell / 9 + 1);
    name += 'c';
    name += std::to_string(cell % 9 + 1);
    const int given = grid[static_cast<std::size_t>(cell)];
    if (given == 0)
      model.add_variable(name, 1, 9);
    else
      model.add_variable(name, given, given);
  }
  const auto peers = [](int a, int b) {
    return a / 9 == b / 9 || a % 9 == b % 9 || (a / 27 == b / 27 && (a % 9) / 3 == (b % 9) / 3);
  };
  for (std::uint32_t a = 0; a < 81; ++a) {
    for (std::uint32_t b = a + 1; b < 81; ++b) {
      if (peers(static_cast<int>(a), static_cast<int>(b))) {
        model.add_binary(
            csp::Variable{a}, csp::Variable{b}, [](csp::Value x, csp::Value y) { return x != y; });
      }
    }
  }
  return model;
}

}  // namespace csp_examples
