// Postprocessor `manufactured errors' (built when the scene has a
// manufactured solution): the errors of the discrete solution against the
// exact one (non-dimensional).
#include <permeate/fluid/flow_integrals.h>
#include <permeate/postprocess/flow_diagnostics.h>

namespace permeate
{
  namespace
  {
    template <int dim>
    class ManufacturedErrors : public FlowPostprocessor<dim>
    {
    public:
      static bool
      built_automatically(const PostprocessorScene &s)
      {
        return s.manufactured_solution;
      }
      static constexpr int column_group = 2;

      std::vector<std::string>
      names() const override
      {
        return {"velocity_l2_error", "pressure_l2_error", "velocity_h1_error"};
      }

      std::vector<double>
      values(const FlowDiagnostics<dim> &d) const override
      {
        const auto e = FlowIntegrals<dim>(d.get_solver()).manufactured_errors();
        return {e[0], e[1], e[2]};
      }
    };

  } // namespace

  PERMEATE_REGISTER_POSTPROCESSOR(
    ManufacturedErrors,
    "manufactured errors",
    "velocity_l2_error, pressure_l2_error, velocity_h1_error "
    "(non-dimensional; with a `Manufactured solution')")
} // namespace permeate
