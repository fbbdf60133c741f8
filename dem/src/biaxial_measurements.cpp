#include "rampart/dem/biaxial_measurements.hpp"

#include <algorithm>
#include <cmath>

#include "rampart/base/angles.hpp"

namespace rampart::dem {
namespace {

// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0.0;
}

}  // namespace

BiaxialStrains biaxial_strains(double H0, double W0, double H, double W) {
  BiaxialStrains e;
  e.axial = (H0 - H) / H0;
  e.lateral = (W0 - W) / W0;
  e.volumetric = e.axial + e.lateral;
  e.deviatoric = 0.5 * (e.axial - e.lateral);
  return e;
}

double mobilised_friction_deg(double sigma1, double sigma3) {
  const double sum = sigma1 + sigma3;
  if (!(sum > 0)) return 0.0;
  const double ratio = std::clamp((sigma1 - sigma3) / sum, -1.0, 1.0);
  return deg(std::asin(ratio));
}

void summarise_biaxial_rows(const std::vector<BiaxialRow>& rows,
                            bool small_strain, BiaxialSummary* s) {
  if (rows.empty()) return;
  const BiaxialRow& first = rows.front();
  const BiaxialRow& last = rows.back();
  s->void_ratio_initial = first.void_ratio;
  s->coordination_initial = first.coordination;
  s->volumetric_strain_final = last.strain.volumetric;
  s->phi_peak_deg = first.phi_mob_deg;
  s->axial_strain_at_peak = first.strain.axial;
  for (const BiaxialRow& r : rows)
    if (r.phi_mob_deg > s->phi_peak_deg) {
      s->phi_peak_deg = r.phi_mob_deg;
      s->axial_strain_at_peak = r.strain.axial;
    }
  // The window: rows in the last third of the axial strain reached.
  const double from = first.strain.axial +
                      (2.0 / 3.0) * (last.strain.axial - first.strain.axial);
  std::vector<double> e1, phi, ev;
  double z = 0;
  for (const BiaxialRow& r : rows)
    if (r.strain.axial >= from) {
      e1.push_back(r.strain.axial);
      phi.push_back(r.phi_mob_deg);
      ev.push_back(r.strain.volumetric);
      z += r.coordination;
    }
  const double n = static_cast<double>(phi.size());
  double mean_phi = 0;
  for (double p : phi) mean_phi += p;
  s->phi_crit_deg = mean_phi / n;
  s->coordination_crit = z / n;
  const double span = e1.back() - e1.front();
  if (e1.size() >= 3 && span > 0) {
    s->crit_phi_change_deg = slope(e1, phi) * span;
    s->crit_volumetric_change = slope(e1, ev) * span;
    s->critical_state = std::abs(s->crit_phi_change_deg) < 1.0 &&
                        std::abs(s->crit_volumetric_change) < 0.002;
  }
  if (small_strain && rows.size() >= 2) {
    const double dgamma =
        2.0 * (last.strain.deviatoric - first.strain.deviatoric);
    if (dgamma > 0) s->G0 = (last.t - first.t) / dgamma;
  }
}

}  // namespace rampart::dem
