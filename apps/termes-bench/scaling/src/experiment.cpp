#include "scaling/experiment.hpp"

#include <charconv>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "scaling/ladder.hpp"

namespace termes::scaling {

Experiment fig4_experiment(bool quick) {
  Experiment experiment;
  experiment.families.assign(std::begin(fig4_families), std::end(fig4_families));
  if (quick) {
    experiment.max_locations = 100'000;
    experiment.settings.runs = 3;
    experiment.settings.time_limit_seconds = 3;
  } else {
    experiment.max_locations = 1'000'000;
    experiment.settings.runs = 10;
    experiment.settings.time_limit_seconds = 300;
  }
  return experiment;
}

std::vector<Series> make_series(const std::vector<const Compiler*>& compilers,
                                const std::vector<Family>& families,
                                const std::vector<std::uint32_t>& ladder) {
  std::vector<Series> series;
  for (const Compiler* compiler : compilers)
    for (const Family family : families) {
      std::vector<std::uint32_t> sizes = sizes_for_family(ladder, family);
      if (!sizes.empty()) series.push_back({compiler, family, std::move(sizes)});
    }
  return series;
}

namespace {

std::uint32_t parse_count(std::string_view text, std::string_view whole) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size())
    throw std::invalid_argument(
        fmt::format("--shard {}: expected i/n with whole numbers 1 <= i <= n", whole));
  return value;
}

}  // namespace

Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos)
    throw std::invalid_argument(
        fmt::format("--shard {}: expected i/n, e.g. 3/8 for the third of eight parts", text));
  const Shard shard{parse_count(text.substr(0, slash), text),
                    parse_count(text.substr(slash + 1), text)};
  if (shard.index < 1 || shard.count < 1 || shard.index > shard.count)
    throw std::invalid_argument(fmt::format("--shard {}: expected i/n with 1 <= i <= n", text));
  return shard;
}

std::vector<Series> select_shard(const std::vector<Series>& all, Shard shard) {
  std::vector<Series> part;
  for (std::size_t k = shard.index - 1; k < all.size(); k += shard.count) part.push_back(all[k]);
  return part;
}

}  // namespace termes::scaling
