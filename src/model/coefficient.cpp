#include "accelcal/model/coefficient.hpp"

#include <array>

namespace accelcal::model {

namespace {

constexpr double kMilli = 1e3, kMicro = 1e6;  // A/g to mA/g; g or rad to µg or µrad

constexpr std::array<CoefficientInfo, kCoefficientCount> kInfo{{
    {Coefficient::k1, "K1", "k1_mA_per_g", "K1", "mA/g", kMilli},
    {Coefficient::k0, "K0", "k0_ug", "K0", "µg", kMicro},
    {Coefficient::delta_o, "delta_o", "delta_o_urad", "δo", "µrad", kMicro},
    {Coefficient::delta_p, "delta_p", "delta_p_urad", "δp", "µrad", kMicro},
    {Coefficient::k2, "K2", "k2_ug_per_g2", "K2", "µg/g²", kMicro},
    {Coefficient::k3, "K3", "k3_ug_per_g3", "K3", "µg/g³", kMicro},
    {Coefficient::kip, "Kip", "kip_ug_per_g2", "Kip", "µg/g²", kMicro},
    {Coefficient::kio, "Kio", "kio_ug_per_g2", "Kio", "µg/g²", kMicro},
    {Coefficient::kpp, "Kpp", "kpp_ug_per_g2", "Kpp", "µg/g²", kMicro},
    {Coefficient::koo, "Koo", "koo_ug_per_g2", "Koo", "µg/g²", kMicro},
}};

}  // namespace

std::span<const CoefficientInfo> coefficients() {
  return kInfo;
}

const CoefficientInfo& info(Coefficient c) {
  return kInfo[static_cast<std::size_t>(c)];
}

const CoefficientInfo* coefficient_by_key(std::string_view key) {
  for (const auto& c : kInfo)
    if (c.key == key) return &c;
  return nullptr;
}

const CoefficientInfo* coefficient_by_name(std::string_view name) {
  for (const auto& c : kInfo)
    if (c.name == name) return &c;
  return nullptr;
}

std::string coefficient_names() {
  std::string names;
  for (const auto& c : coefficients()) names += (names.empty() ? "" : ", ") + std::string(c.name);
  return names;
}

std::string label(const CoefficientInfo& c) {
  return std::string(c.symbol) + " (" + std::string(c.unit) + ")";
}

double& value_of(Coefficients& c, Coefficient id) {
  switch (id) {
    case Coefficient::k1:
      return c.k1_A_per_g;
    case Coefficient::k0:
      return c.k0_g;
    case Coefficient::delta_o:
      return c.delta_o_rad;
    case Coefficient::delta_p:
      return c.delta_p_rad;
    case Coefficient::k2:
      return c.k2_g_per_g2;
    case Coefficient::k3:
      return c.k3_g_per_g3;
    case Coefficient::kip:
      return c.kip_g_per_g2;
    case Coefficient::kio:
      return c.kio_g_per_g2;
    case Coefficient::kpp:
      return c.kpp_g_per_g2;
    case Coefficient::koo:
      return c.koo_g_per_g2;
  }
  return c.k1_A_per_g;  // not reached: every enumerator is handled above
}

}  // namespace accelcal::model
