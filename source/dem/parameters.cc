// Validation of the DEM parameter structs and the Debye parameter (paper
// eq 23): kappa = sqrt(2 n z^2 e^2 / (eps_r eps_0 k T)), n = c N_A 1000 the
// number density of each ion species [1/m^3] for c in mol/L.
#include <permeate/dem/parameters.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace permeate
{
  namespace dem
  {
    namespace
    {
      void
      require(const bool         condition,
              const std::string &name,
              const double       value,
              const std::string &range)
      {
        if (!condition)
        {
          std::ostringstream message;
          message << "DEM parameter '" << name << "' = " << value
                  << " is out of range: it must be " << range << ".";
          throw std::invalid_argument(message.str());
        }
      }
    } // namespace

    void
    MaterialParameters::validate() const
    {
      require(particle_diameter > 0 && std::isfinite(particle_diameter),
              "particle diameter",
              particle_diameter,
              "> 0 [m]");
      require(particle_density > 0 && std::isfinite(particle_density),
              "particle density",
              particle_density,
              "> 0 [kg/m^3]");
      require(youngs_modulus > 0 && std::isfinite(youngs_modulus),
              "Young's modulus",
              youngs_modulus,
              "> 0 [Pa]");
      require(poisson_ratio > -1.0 && poisson_ratio < 0.5,
              "Poisson ratio",
              poisson_ratio,
              "in (-1, 0.5)");
      require(depth > 0 && std::isfinite(depth), "depth", depth, "> 0 [m]");
    }

    void
    ContactParameters::validate() const
    {
      require(friction_coefficient >= 0 && std::isfinite(friction_coefficient),
              "friction coefficient",
              friction_coefficient,
              ">= 0");
      require(damping_ratio >= 0 && std::isfinite(damping_ratio),
              "damping ratio",
              damping_ratio,
              ">= 0");
      require(tangential_ratio > 0 && tangential_ratio <= 10,
              "tangential stiffness ratio",
              tangential_ratio,
              "in (0, 10]");
      require(hertz_reference_velocity > 0,
              "Hertz reference velocity",
              hertz_reference_velocity,
              "> 0 [m/s]");
    }

    void
    DLVOParameters::validate() const
    {
      require(hamaker_constant >= 0 && hamaker_constant < 1e-17,
              "Hamaker constant",
              hamaker_constant,
              "in [0, 1e-17) [J]");
      require(std::abs(zeta_potential) < 1.0,
              "zeta potential",
              zeta_potential,
              "in (-1, 1) [V]");
      require(relative_permittivity >= 1,
              "relative permittivity",
              relative_permittivity,
              ">= 1");
      require(valency > 0, "electrolyte ionic valency", valency, "> 0");
      require(temperature > 0, "temperature", temperature, "> 0 [K]");
      require(electrolyte_concentration > 0 && electrolyte_concentration <= 10,
              "electrolyte concentration",
              electrolyte_concentration,
              "in (0, 10] [mol/L]");
      require(minimum_separation > 0 && minimum_separation < 1e-7,
              "minimum separation",
              minimum_separation,
              "in (0, 1e-7) [m]");
      require(cutoff > minimum_separation,
              "DLVO cutoff",
              cutoff,
              "> minimum separation [m]");
      require(taper_fraction >= 0 && taper_fraction < 1,
              "taper fraction",
              taper_fraction,
              "in [0, 1)");
    }

    double
    DLVOParameters::debye_kappa() const
    {
      using namespace constants;
      const double n = electrolyte_concentration * 1000.0 * avogadro;
      return std::sqrt(2.0 * n * valency * valency * elementary_charge
                       * elementary_charge
                       / (relative_permittivity * vacuum_permittivity
                          * boltzmann * temperature));
    }

    void
    GravityParameters::validate() const
    {
      for (const double g : gravity)
        require(std::isfinite(g), "gravity", g, "finite [m/s^2]");
      require(fluid_density >= 0,
              "fluid density",
              fluid_density,
              ">= 0 [kg/m^3]");
    }

    void
    IntegratorParameters::validate() const
    {
      require(contact_time_fraction > 0 && contact_time_fraction <= 0.5,
              "contact time fraction",
              contact_time_fraction,
              "in (0, 0.5]");
      require(max_displacement_fraction > 0 && max_displacement_fraction <= 0.5,
              "maximum displacement fraction",
              max_displacement_fraction,
              "in (0, 0.5]");
      require(neighbour_skin > 0, "neighbour skin", neighbour_skin, "> 0 [m]");
      require(max_substeps > 0,
              "maximum sub-steps",
              static_cast<double>(max_substeps),
              ">= 1");
    }

    void
    FeedParameters::validate() const
    {
      require(volume_fraction >= 0 && volume_fraction < 0.9,
              "feed volume fraction",
              volume_fraction,
              "in [0, 0.9)");
      require(std::isfinite(inflow_velocity),
              "inflow velocity",
              inflow_velocity,
              "finite [m/s]");
      require(!enabled || inflow_velocity > 0,
              "inflow velocity",
              inflow_velocity,
              "> 0 [m/s] when the feed is enabled");
      require(minimum_gap >= 0, "feed minimum gap", minimum_gap, ">= 0 [m]");
      require(attempts >= 1, "feed attempts", attempts, ">= 1");
      if (size_distribution == SizeDistribution::log_normal)
        require(diameter_spread > 0 && diameter_spread <= 1,
                "Diameter spread",
                diameter_spread,
                "in (0, 1] (the standard deviation of ln d) with the "
                "log-normal size distribution");
      if (size_distribution == SizeDistribution::list)
      {
        if (diameters.empty())
          throw std::invalid_argument(
            "DEM parameter 'Diameters': the list size distribution needs at "
            "least one diameter [m]");
        if (diameters.size() != number_fractions.size())
          throw std::invalid_argument(
            "DEM parameter 'Number fractions': give one fraction for each of "
            "the "
            + std::to_string(diameters.size()) + " Diameters (got "
            + std::to_string(number_fractions.size()) + ")");
        double sum = 0;
        for (std::size_t i = 0; i < diameters.size(); ++i)
        {
          require(diameters[i] > 0 && std::isfinite(diameters[i]),
                  "Diameters",
                  diameters[i],
                  "> 0 [m] for every size");
          require(number_fractions[i] > 0 && number_fractions[i] <= 1,
                  "Number fractions",
                  number_fractions[i],
                  "in (0, 1] for every size");
          sum += number_fractions[i];
        }
        require(std::abs(sum - 1) <= 1e-9,
                "Number fractions",
                sum,
                "summing to 1 within 1e-9 (this is their sum)");
      }
    }

    std::pair<double, double>
    FeedParameters::diameter_range(const double mean_diameter) const
    {
      switch (size_distribution)
      {
        case SizeDistribution::log_normal:
        {
          const double s = diameter_spread;
          const double m = std::log(mean_diameter) - s * s / 2;
          return {std::exp(m - 3 * s), std::exp(m + 3 * s)};
        }
        case SizeDistribution::list:
          if (!diameters.empty())
            return {*std::min_element(diameters.begin(), diameters.end()),
                    *std::max_element(diameters.begin(), diameters.end())};
          break;
        case SizeDistribution::monodisperse:
          break;
      }
      return {mean_diameter, mean_diameter};
    }

    double
    FeedParameters::diameter_of(const std::uint64_t n,
                                const double        mean_diameter) const
    {
      if (size_distribution == SizeDistribution::monodisperse)
        return mean_diameter;
      // A generator of its own for particle n (a Weyl step of the seed),
      // so that the sizes do not take numbers from the positions' stream.
      std::mt19937_64 g(seed ^ (0x9E3779B97F4A7C15ULL * (n + 1)));
      const auto      uniform
        = [&g] { return static_cast<double>(g() >> 11) * 0x1.0p-53; }; // [0, 1)
      if (size_distribution == SizeDistribution::list)
      {
        const double u   = uniform();
        double       cum = 0;
        for (std::size_t i = 0; i + 1 < diameters.size(); ++i)
        {
          cum += number_fractions[i];
          if (u < cum)
            return diameters[i];
        }
        return diameters.back();
      }
      // Log-normal by Box-Muller, truncated at 3 sigma by redrawing.
      constexpr double two_pi = 6.283185307179586476925;
      const double     s      = diameter_spread;
      const double     m      = std::log(mean_diameter) - s * s / 2;
      for (;;)
      {
        const double z = std::sqrt(-2 * std::log(1 - uniform()))
                         * std::cos(two_pi * uniform());
        if (std::abs(z) <= 3)
          return std::exp(m + s * z);
      }
    }

    void
    Parameters::validate() const
    {
      material.validate();
      contact.validate();
      dlvo.validate();
      gravity.validate();
      integrator.validate();
      feed.validate();
    }
  } // namespace dem
} // namespace permeate
