#include "accelcal/model/static_model.hpp"

namespace accelcal::model {

std::string_view code(Mounting m) {
  return m == Mounting::output_axis_along_head ? "oa" : "pa";
}

std::optional<Mounting> parse_mounting(std::string_view c) {
  if (c == "oa") return Mounting::output_axis_along_head;
  if (c == "pa") return Mounting::pendulous_axis_along_head;
  return std::nullopt;
}

std::string_view code(Direction d) {
  return d == Direction::forward ? "forward" : "reverse";
}

std::optional<Direction> parse_direction(std::string_view c) {
  if (c == "forward") return Direction::forward;
  if (c == "reverse") return Direction::reverse;
  return std::nullopt;
}

std::string_view to_string(Mounting m) {
  switch (m) {
    case Mounting::output_axis_along_head:
      return "output_axis_along_head";
    case Mounting::pendulous_axis_along_head:
      return "pendulous_axis_along_head";
  }
  return "unknown";
}

}  // namespace accelcal::model
