// Postprocessor `channel' (built in every channel scene): the pressure drop
// and the flux through the outlet.
#include <permeate/postprocess/flow_diagnostics.h>

namespace permeate
{
  namespace
  {
    template <int dim>
    class ChannelDiagnostics : public FlowPostprocessor<dim>
    {
    public:
      static bool
      built_automatically(const PostprocessorScene &s)
      {
        return s.geometry == GeometryType::channel;
      }
      static constexpr int column_group = 0;

      std::vector<std::string>
      names() const override
      {
        return {"dp_total", "flux"};
      }

      std::vector<double>
      values(const FlowDiagnostics<dim> &d) const override
      {
        return {d.total_pressure_drop(),
                d.boundary_mean_pressure_and_flux(BoundaryIds::outlet).second};
      }
    };

  } // namespace

  PERMEATE_REGISTER_POSTPROCESSOR(
    ChannelDiagnostics,
    "channel",
    "dp_total [Pa], flux through the outlet [m^2/s per unit depth in "
    "2D, m^3/s in 3D] (channel)")
} // namespace permeate
