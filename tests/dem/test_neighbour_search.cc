// Cell-list neighbour search against brute force: the same pair set, in the
// same canonical (id) order, for polydisperse particles in 2D and 3D, with
// and without periodic lateral boundaries, for several ranges.
#include <permeate/dem/neighbour_search.h>

#include "check.h"

#include <algorithm>
#include <random>
#include <string>

using namespace permeate::dem;

namespace
{
  template <int dim>
  void
  compare(dem_test::Checker &check,
          const bool         periodic,
          const double       range,
          const int          n)
  {
    std::mt19937_64            rng(42 + n);
    auto                       u = [&]() { return (rng() >> 11) * 0x1.0p-53; };
    std::vector<Particle<dim>> particles(n);
    Periodicity<dim>           period;
    Vector<dim>                L;
    L.setConstant(30e-6);
    for (int k = 1; k < dim; ++k)
    {
      period.periodic[k] = periodic;
      period.period(k)   = L(k);
    }
    for (int p = 0; p < n; ++p)
    {
      // Shuffled ids: canonical order must come from ids, not storage.
      particles[p].id     = 1000 + (p * 7919) % n;
      particles[p].radius = (0.3 + 0.4 * u()) * 1e-6;
      for (int k = 0; k < dim; ++k)
        particles[p].position(k) = L(k) * u();
    }
    std::vector<NeighbourPair> fast, slow;
    CellList<dim>              cells;
    cells.find_pairs(particles, period, range, fast);
    find_pairs_brute_force(particles, period, range, slow);
    bool same = fast.size() == slow.size();
    for (std::size_t i = 0; same && i < fast.size(); ++i)
      same = fast[i].i == slow[i].i && fast[i].j == slow[i].j;
    bool ordered = true;
    for (std::size_t i = 0; i < fast.size(); ++i)
    {
      ordered = ordered && particles[fast[i].i].id < particles[fast[i].j].id;
      if (i > 0)
      {
        const auto a = std::make_pair(particles[fast[i - 1].i].id,
                                      particles[fast[i - 1].j].id);
        const auto b
          = std::make_pair(particles[fast[i].i].id, particles[fast[i].j].id);
        ordered = ordered && a < b;
      }
    }
    const std::string what
      = std::to_string(dim) + "D, " + (periodic ? "periodic" : "walls")
        + ", N = " + std::to_string(n) + ", range "
        + std::to_string(range * 1e6) + " um: " + std::to_string(fast.size())
        + " pairs, " + std::to_string(cells.n_cells()) + " cells";
    check.truth(what + " — identical to brute force", same && !fast.empty());
    check.truth(what + " — canonical id order", ordered);
  }
} // namespace

int
main()
{
  dem_test::Checker check;
  for (const bool periodic : {false, true})
    for (const double range : {0.0, 0.1e-6, 2e-6})
    {
      compare<2>(check, periodic, range, 1500);
      compare<3>(check, periodic, range, 3000);
    }
  // Tiny periodic box: fewer than three cells across.
  compare<2>(check, true, 9e-6, 200);
  return check.result();
}
