// Postprocessor `energy' (built when `Output/Energy diagnostics' is true):
// the kinetic energy, the viscous dissipation and the divergence of the
// discrete velocity, in SI per unit depth.
#include <permeate/fluid/flow_integrals.h>
#include <permeate/postprocess/flow_diagnostics.h>

namespace permeate
{
  namespace
  {
    template <int dim>
    class EnergyDiagnostics : public FlowPostprocessor<dim>
    {
    public:
      static bool
      built_automatically(const PostprocessorScene &s)
      {
        return s.energy_diagnostics;
      }
      static constexpr int column_group = 1;

      std::vector<std::string>
      names() const override
      {
        return {"kinetic_energy",
                "dissipation",
                "divergence_l2",
                "weak_divergence_max"};
      }

      std::vector<double>
      values(const FlowDiagnostics<dim> &d) const override
      {
        // SI per unit depth: energy rho U^2 L^2 [J/m], power rho U^3 L
        // [W/m], ||div u|| (U/L) L [m/s], mean divergence U/L [1/s].
        const auto e
          = FlowIntegrals<dim>(d.get_solver()).energy_and_divergence();
        const Scaling &sc = d.get_domain().scaling();
        const double   U = sc.velocity, L = sc.length, rho = sc.density;
        return {e.kinetic_energy * rho * U * U * L * L,
                e.dissipation * rho * U * U * U * L,
                e.divergence_l2 * U,
                e.weak_divergence_max * U / L};
      }
    };

  } // namespace

  PERMEATE_REGISTER_POSTPROCESSOR(
    EnergyDiagnostics,
    "energy",
    "kinetic_energy [J/m], dissipation [W/m], divergence_l2 [m/s], "
    "weak_divergence_max [1/s] (with `Output/Energy diagnostics' = true)")
} // namespace permeate
