#include "accelcal/model/static_model.hpp"

namespace accelcal::model {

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
