// Postprocessor `cylinder' (built in every cylinder-in-channel scene): the
// force on the cylinder and the quantities of the DFG benchmark (Schaefer
// and Turek 1996).
#include <permeate/fluid/flow_integrals.h>
#include <permeate/postprocess/flow_diagnostics.h>

namespace permeate
{
  namespace
  {
    template <int dim>
    class CylinderDiagnostics : public FlowPostprocessor<dim>
    {
    public:
      static bool
      built_automatically(const PostprocessorScene &s)
      {
        return s.geometry == GeometryType::cylinder_in_channel;
      }
      static constexpr int column_group = 0;

      std::vector<std::string>
      names() const override
      {
        return {"drag",
                "lift",
                "drag_coefficient",
                "lift_coefficient",
                "dp_probe",
                "dp_total"};
      }

      std::vector<double>
      values(const FlowDiagnostics<dim> &d) const override
      {
        using dealii::Point;
        const Domain<dim>           &domain = d.get_domain();
        const Scaling               &sc     = domain.scaling();
        const dealii::Tensor<1, dim> f
          = FlowIntegrals<dim>(d.get_solver())
              .boundary_force(BoundaryIds::obstacle);
        // C = 2 F / (rho U^2 D): non-dimensional F' = F / (rho U^2 L).
        const double c = 2. / domain.obstacle_diameter;
        return {f[0] * sc.force_per_depth(),
                f[1] * sc.force_per_depth(),
                c * f[0],
                c * f[1],
                d.pressure_at(Point<dim>(0.15 / sc.length, 0.2 / sc.length))
                  - d.pressure_at(
                    Point<dim>(0.25 / sc.length, 0.2 / sc.length)),
                d.total_pressure_drop()};
      }
    };

  } // namespace

  PERMEATE_REGISTER_POSTPROCESSOR(
    CylinderDiagnostics,
    "cylinder",
    "drag, lift [N/m], their coefficients 2 F / (rho U^2 D), dp_probe, "
    "dp_total [Pa] (cylinder in channel)")
} // namespace permeate
