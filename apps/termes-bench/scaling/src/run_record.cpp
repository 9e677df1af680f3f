#include "scaling/run_record.hpp"

namespace termes::scaling {

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::map:
      return "map";
    case RunStatus::unbuildable:
      return "unbuildable";
    case RunStatus::undecided:
      return "undecided";
    case RunStatus::timeout:
      return "timeout";
    case RunStatus::crash:
      return "crash";
  }
  return "?";
}

std::optional<RunStatus> run_status_from_string(std::string_view name) {
  for (const RunStatus status : all_run_statuses)
    if (name == to_string(status)) return status;
  return std::nullopt;
}

bool finished(RunStatus status) {
  return status == RunStatus::map || status == RunStatus::unbuildable ||
         status == RunStatus::undecided;
}

}  // namespace termes::scaling
