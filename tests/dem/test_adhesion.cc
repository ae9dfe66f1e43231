// Adhesion in the DLVO primary minimum and the barrier in front of it
// (issue 18), for a disk driven towards the membrane face (2D, per unit
// depth b) by a constant force P with a linear drag -c v standing for the
// fluid (overdamped: the drag time m/c = 8e-7 s is 1/500 of the approach), so
// that the particle ends where the forces balance. Expected values come from
// the paper's eqs 21-22 written out here (not from the models), with the
// regularisation H >= H_min and the taper to the cutoff of doc/dem.md:
//   N(H) = taper(H) [F_e(H) - F_v(H)]     (net DLVO repulsion, sphere-plate)
//   F_bar = max_H N(H)                      (the barrier, as a force)
//   F_adh = F_v(H_min) - F_e(H_min)         (what holds a touching disk)
// The deterministic DEM has no Brownian motion, so the barrier that decides
// capture is the force F_bar, not the energy barrier in kT that decides it
// for a Brownian colloid; both are printed for each electrolyte (the table
// of doc/dem.md, "Adhesion and the barrier").
//
// Cases:
//  1. the default electrolyte (pure water, zeta = -40 mV): a push
//     P = F_bar / 2 stops the disk at the outer root of N(H) = P, it never
//     touches; reversed, the push takes it away;
//  2. the same electrolyte, a push 2 F_bar (a fluid drag: in the paper's
//     scenes the drag is about 1e3 F_bar): the disk passes the barrier and
//     touches, with the overlap (F_adh + P) / K_n of the linear contact law;
//     a pull F_adh / 2 leaves it in contact (overlap (F_adh - pull) / K_n),
//     a pull 2 F_adh releases it;
//  3. a screened double layer (0.1 mol/L, zeta = -10 mV): no barrier
//     (F_bar <= 0), the weak push of case 1 brings the disk into contact; a
//     pull F_adh / 2 leaves it there, 2 F_adh releases it.
// So a touching disk stays at either electrolyte (F_adh differs by 0.5%):
// the electrolyte decides whether a weakly driven particle reaches the
// primary minimum, not whether one in it stays.
#include <permeate/dem/particle_system.h>

#include "check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace permeate::dem;

namespace
{
  constexpr double pi = 3.14159265358979323846;

  /// Eqs 21-23, sphere-plate (R* = r), per unit depth b, regularised and
  /// tapered as doc/dem.md states; written out independently of the models.
  struct SpherePlateLaw
  {
    double A, eps, zeta, kappa, r, b, H_min, H_cut, taper_fraction;

    explicit SpherePlateLaw(const Parameters &p)
        : A(p.dlvo.hamaker_constant)
        , eps(p.dlvo.relative_permittivity * 8.8541878128e-12)
        , zeta(p.dlvo.zeta_potential)
        , kappa(std::sqrt(2 * p.dlvo.electrolyte_concentration * 1000
                          * 6.02214076e23 * std::pow(1.602176634e-19, 2)
                          / (eps * 1.380649e-23 * p.dlvo.temperature)))
        , r(0.5 * p.material.particle_diameter)
        , b(p.material.depth)
        , H_min(p.dlvo.minimum_separation)
        , H_cut(p.dlvo.cutoff)
        , taper_fraction(p.dlvo.taper_fraction)
    {
    }

    double
    taper(const double H) const
    {
      const double start = (1 - taper_fraction) * H_cut;
      if (H <= start)
        return 1;
      if (H >= H_cut)
        return 0;
      const double s = (H - start) / (H_cut - start);
      return 1 - s * s * (3 - 2 * s);
    }
    double
    van_der_waals(double H) const // eq 21, A r / (6 H^2)
    {
      H = std::max(H, H_min);
      return A * r / (6 * H * H) / b;
    }
    double
    double_layer(double H) const // eq 22, 4 pi r kappa eps zeta^2 ...
    {
      H              = std::max(H, H_min);
      const double x = std::exp(-kappa * H);
      return 4 * pi * r * kappa * eps * zeta * zeta * x / (1 + x) / b;
    }
    double
    net_repulsion(const double H) const
    {
      return taper(H) * (double_layer(H) - van_der_waals(H));
    }
    /// Potential [J/m] of the untapered laws (the energy of doc/dem.md).
    double
    potential(double H) const
    {
      H = std::max(H, H_min);
      return (-A * r / (6 * H)
              + 4 * pi * r * eps * zeta * zeta
                  * std::log1p(std::exp(-kappa * H)))
             / b;
    }
    double
    adhesion() const
    {
      return van_der_waals(H_min) - double_layer(H_min);
    }
    /// The barrier as a force: max of N(H) over (H_min, H_cut) and where.
    std::pair<double, double>
    barrier() const
    {
      double best = -1e300, at = H_min;
      for (double H = H_min; H < H_cut; H *= 1.0005)
        if (net_repulsion(H) > best)
          best = net_repulsion(H), at = H;
      return {best, at};
    }
  };

  struct Outcome
  {
    double min_gap, gap, speed;
  };

  /// Drives the disk at gap @p gap0 from the membrane face with force
  /// @p push along +x (negative: a pull) and drag -c v for @p duration.
  /// Returns the smallest and the final gap, and the final speed.
  Outcome
  drive(ParticleSystem<2> &system,
        const double       push,
        const double       drag,
        const double       duration,
        const double       dt,
        const double       x0)
  {
    Outcome      o{1e300, 0, 0};
    const auto   steps = static_cast<long>(std::llround(duration / dt));
    const double r     = system.particles()[0].radius;
    for (long n = 0; n < steps; ++n)
    {
      const auto &p = system.particles()[0];
      Vector<2>   f = -drag * p.velocity;
      f(0) += push;
      system.mutable_particles()[0].hydrodynamic_force = f;
      system.mutable_particles()[0].hydrodynamic_torque
        = AngularVector<2>::Zero();
      system.advance(dt);
      o.min_gap
        = std::min(o.min_gap, x0 - system.particles()[0].position(0) - r);
    }
    const auto &p = system.particles()[0];
    o.gap         = x0 - p.position(0) - r;
    o.speed       = p.velocity.norm();
    return o;
  }

  /// Root of N(H) = P between @p lo (N > P) and @p hi (N < P).
  double
  root(const SpherePlateLaw &law, const double P, double lo, double hi)
  {
    for (int i = 0; i < 200; ++i)
    {
      const double mid                         = 0.5 * (lo + hi);
      ((law.net_repulsion(mid) > P) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }

  void
  print_barrier(const char *name, const SpherePlateLaw &law)
  {
    const double kT    = 1.380649e-23 * 293.15 / law.b; // J/m per unit depth
    const auto   bar   = law.barrier();
    double       V_max = -1e300, V_at = law.H_min;
    for (double H = law.H_min; H < law.H_cut; H *= 1.0005)
      if (law.potential(H) > V_max)
        V_max = law.potential(H), V_at = H;
    std::printf("%s: Debye length %.4g nm; F_adh = %.4g N/m (%.4g N x b); "
                "barrier force max N = %.4g N/m (%.4g N x b) at %.4g nm; "
                "potential: primary minimum %.4g kT at H_min, maximum %.4g kT "
                "at %.4g nm (3D equivalents, V b / kT); at H_min F_v / F_e "
                "= %.4g\n",
                name,
                1e9 / law.kappa,
                law.adhesion(),
                law.adhesion() * law.b,
                bar.first,
                bar.first * law.b,
                bar.second * 1e9,
                law.potential(law.H_min) / kT,
                V_max / kT,
                V_at * 1e9,
                law.van_der_waals(law.H_min) / law.double_layer(law.H_min));
  }
} // namespace

int
main()
{
  dem_test::Checker check;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);

  Parameters base;
  base.forces         = {"contact", "van der Waals", "double layer"};
  Parameters screened = base;
  screened.dlvo.electrolyte_concentration = 0.1;
  screened.dlvo.zeta_potential            = -0.010;
  const SpherePlateLaw pure_water(base), salt(screened);
  print_barrier("default electrolyte (1e-7 mol/L, -40 mV)", pure_water);
  print_barrier("screened (0.1 mol/L, -10 mV)", salt);
  {
    Parameters salt_only                     = base;
    salt_only.dlvo.electrolyte_concentration = 0.1;
    print_barrier("salt only (0.1 mol/L, -40 mV), printed for the docs",
                  SpherePlateLaw(salt_only));
  }

  MembraneGeometry<2> g; // the paper's: membrane face at x0 = 5.5 um
  const double        x0 = g.membrane_x0, r = pure_water.r;
  const double        m = base.material.particle_density * pi * r * r;
  // K_n of the linear law per unit depth, eq 17 (doc/dem.md).
  const double K_n = 2 * base.material.youngs_modulus
                     / (3 * (1 - std::pow(base.material.poisson_ratio, 2)));
  // Drag c [N s/m^2]: drag time m/c = 8e-7 s, explicit drag step dt = m/(10c).
  const double c = 1e-3, dt = 0.1 * m / c;

  auto start = [&](const Parameters &p, const double gap)
  {
    auto        system = std::make_unique<ParticleSystem<2>>(p, g);
    Particle<2> q;
    q.radius      = r;
    q.position(0) = x0 - r - gap;
    q.position(1) = 1.0e-6; // facing the membrane face, 0.62 um from the corner
    system->add_particle(q);
    return system;
  };

  const auto [F_bar, H_bar] = pure_water.barrier();
  const double F_adh        = pure_water.adhesion();

  // 1. Default electrolyte, weak push: held at the barrier.
  {
    const double P      = 0.5 * F_bar;
    auto         system = start(base, 0.55e-6);
    // From 0.55 um the drift P/c takes 1.4e-4 s to the cutoff; then the
    // approach to the root relaxes on c / N'(H).
    const Outcome o    = drive(*system, P, c, 4e-4, dt, x0);
    const double  H_eq = root(pure_water, P, H_bar, pure_water.H_cut);
    std::printf("1. push F_bar/2: rest gap %.6g nm (outer root of N = P: %.6g "
                "nm), smallest gap %.4g nm\n",
                o.gap * 1e9,
                H_eq * 1e9,
                o.min_gap * 1e9);
    check.close("1. default electrolyte, push F_bar/2: rests at the root of "
                "N(H) = P",
                o.gap,
                H_eq,
                5e-8); // measured 9.5e-9: what is left of the relaxation
    check.truth("1. ... and never comes within 100 nm of the face",
                o.min_gap > 100e-9);
    check.less("1. ... at rest (speed [m/s])", o.speed, 1e-9);
    const Outcome away = drive(*system, -P, c, 2e-4, dt, x0);
    check.truth("1. reversed, the push takes it away (beyond the cutoff)",
                away.gap > pure_water.H_cut);
  }

  // 2. Default electrolyte, strong push: through the barrier, adheres.
  for (const bool screened_case : {false, true})
  {
    const Parameters     &p   = screened_case ? screened : base;
    const SpherePlateLaw &law = screened_case ? salt : pure_water;
    const std::string     tag = screened_case ? "3. screened" : "2. default";
    const double          adh = law.adhesion();
    if (screened_case)
      check.truth("3. screened: no barrier (max N <= 0)",
                  law.barrier().first <= 0);
    const double  P      = screened_case ? 0.5 * F_bar : 2 * F_bar;
    auto          system = start(p, screened_case ? 0.55e-6 : 0.3e-6);
    const Outcome in     = drive(*system, P, c, 6e-4, dt, x0);
    std::printf("%s, push %.3g N/m: gap %.6g nm, overlap expected %.6g nm\n",
                tag.c_str(),
                P,
                in.gap * 1e9,
                (adh + P) / K_n * 1e9);
    check.close(tag + ": in contact, overlap (F_adh + P) / K_n",
                -in.gap,
                (adh + P) / K_n,
                2e-9); // measured 1.9e-10 (rounding of an overlap of 1e-11 m)
    const Outcome held = drive(*system, -0.5 * adh, c, 1e-5, dt, x0);
    check.close(tag + ": pulled by F_adh/2, stays: overlap (F_adh/2) / K_n",
                -held.gap,
                0.5 * adh / K_n,
                2e-9); // measured 4.4e-10, as above
    check.truth(tag + ": ... and never left contact", held.gap < 0);
    // Net pull F_adh: about 1e8 m/s^2 (inertial over the drag time m/c), so
    // 2e-7 s takes it about 2 um from the face.
    const Outcome freed = drive(*system, -2 * adh, c, 2e-7, dt, x0);
    std::printf("%s: pulled by 2 F_adh: gap %.4g nm after 2e-7 s\n",
                tag.c_str(),
                freed.gap * 1e9);
    check.truth(tag + ": pulled by 2 F_adh, released beyond the cutoff",
                freed.gap > law.H_cut);
  }
  check.close("F_adh at both electrolytes within 1% (the primary minimum "
              "holds alike)",
              salt.adhesion(),
              F_adh,
              0.01);
  return check.result();
}
