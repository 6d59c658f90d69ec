#include "gravity_options.hpp"

#include "accelcal/core/constants.hpp"
#include "accelcal/core/error.hpp"
#include "quantity_option.hpp"

namespace accelcal::cli {

GravityOptions add_gravity_options(CLI::App& cmd, GravityArgs& args) {
  GravityOptions o;
  o.m_s2 = cmd.add_option("--gravity-m-s2", args.gravity_m_s2,
                          "The site's gravity, measured, in m/s^2 or with a unit (9.794168, "
                          "\"979416.8 mGal\"); default: not measured, taken as g_n, and the "
                          "coefficients are per local g")
               ->transform(in_unit("m/s^2", "--gravity-m-s2"));
  o.g = cmd.add_option("--gravity-g", args.gravity_g,
                       "The same in units of g_n = 9.80665 m/s^2 (0.998727)");
  o.latitude = cmd.add_option("--latitude-deg", args.latitude_deg,
                              "The site's gravity computed instead: GRS80 normal gravity at this "
                              "geodetic latitude (u 50 mGal for the anomaly it omits)");
  cmd.add_option("--height-m", args.height_m,
                 "Ellipsoidal height for --latitude-deg, m (default 0)")
      ->needs(o.latitude);
  o.m_s2->excludes(o.g)->excludes(o.latitude);
  o.g->excludes(o.latitude);
  return o;
}

std::optional<gravity::SiteGravity> gravity_of(const GravityArgs& a) {
  try {
    if (a.latitude_deg) {
      gravity::ComputedSpec spec;
      spec.latitude_deg = *a.latitude_deg;
      spec.height_m = a.height_m;
      return gravity::computed(spec);
    }
    if (a.gravity_m_s2) return gravity::measured(*a.gravity_m_s2, 0.0, "--gravity-m-s2 given");
    if (a.gravity_g) {
      return gravity::measured(*a.gravity_g * constants::standard_gravity_m_per_s2, 0.0,
                               "--gravity-g given");
    }
  } catch (const Error& e) {
    const char* option = a.latitude_deg   ? "--latitude-deg/--height-m"
                         : a.gravity_m_s2 ? "--gravity-m-s2"
                                          : "--gravity-g";
    throw Error(std::string(option) + ": " + e.message());
  }
  return std::nullopt;
}

}  // namespace accelcal::cli
