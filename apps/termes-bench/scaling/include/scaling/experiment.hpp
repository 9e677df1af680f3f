// What a bench invocation runs: series of (compiler, family) over a size ladder, K runs per size,
// a time limit per run; the fig4 replication (Sec. 7, Fig. 4 A-D of Deng et al. 2018) as a named
// preset; and the split of the work into shards for a cluster's job array.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "termes/compilers/compiler.hpp"
#include "termes/generators/generators.hpp"

namespace termes::scaling {

// One curve of a Fig. 4 panel: a compiler on a family, sizes in increasing order of cost.
// Runs of a series are sequential: after a timeout or crash, its larger sizes (and the
// remaining runs of that size) are skipped.
struct Series {
  const Compiler* compiler = nullptr;
  Family family = Family::flat;
  std::vector<std::uint32_t> sizes;
};

struct BenchSettings {
  std::uint32_t runs = 10;            // per size; the random families use K different seeds
  std::uint64_t first_seed = 1;       // run k (from 1) uses seed first_seed + k - 1
  Height max_height = 7;              // of the random families (Fig. 4 B, C: heights up to 7)
  double time_limit_seconds = 60;     // per run, compilation and validation; 0: no limit
  std::uint64_t memory_limit_mb = 0;  // address-space limit of each run; 0: none
  bool warm_up = true;                // see RunRequest::warm_up
  double holes = 0.05;                // terrain: density of holes and cliffs
  std::uint32_t exits = 1;            // exits, where exits can be (GeneratorOptions::exits)
  StartPlacement start = StartPlacement::corner;  // GeneratorOptions::start
  std::optional<std::uint32_t> bridges;           // castle: GeneratorOptions::bridges
  // Compiler parameters (CompileOptions::parameters) and the explanation budget of every run.
  std::map<std::string, std::string, std::less<>> parameters;
  double explanation_seconds = 0;
};

// The fig4 experiment: the four families x every registered compiler, the default ladder from
// 10 to 10^6 locations, 10 runs, 300 s per run (Edge-CSP needs ~100 s at 10^4 in the paper).
// quick: ladder up to 10^5 locations, 3 runs, 3 s per run; a few minutes on 2 cores.
struct Experiment {
  std::vector<Family> families;
  std::uint64_t max_locations = 0;
  BenchSettings settings;
};
Experiment fig4_experiment(bool quick);

// Every compiler on every family, compilers outermost, each series on `ladder` restricted to the
// sizes the family accepts (sizes_for_family).
std::vector<Series> make_series(const std::vector<const Compiler*>& compilers,
                                const std::vector<Family>& families,
                                const std::vector<std::uint32_t>& ladder);

// Part i of n (1 <= i <= n) of the work, "--shard i/n". The unit of work is a series, so that
// the skip-after-timeout rule holds within each shard: shard i takes series i, i+n, i+2n, ...
// (counting from 1), and the CSVs of all n shards together hold every run exactly once.
struct Shard {
  std::uint32_t index = 1;
  std::uint32_t count = 1;
};
// "i/n"; throws std::invalid_argument saying what is expected.
Shard parse_shard(std::string_view text);
std::vector<Series> select_shard(const std::vector<Series>& all, Shard shard);

}  // namespace termes::scaling
