// Postprocessor `pore' (built in every membrane-pore scene): the TMPs of
// Ishigami et al. (2013), the pressure drop and the pore flux, and with
// several pores each pore's TMP and flux; the
// quantities are defined in include/permeate/postprocess/flow_diagnostics.h.
#include <permeate/postprocess/flow_diagnostics.h>

#include <cmath>
#include <limits>

namespace permeate
{
  namespace
  {
    template <int dim>
    class PoreDiagnostics : public FlowPostprocessor<dim>
    {
    public:
      static bool
      built_automatically(const PostprocessorScene &s)
      {
        return s.geometry == GeometryType::membrane_pore;
      }
      static constexpr int column_group = 0;

      void
      parse_parameters(dealii::ParameterHandler &, const PostprocessorScene &s)
      {
        n_pores = s.n_pores;
      }

      std::vector<std::string>
      names() const override
      {
        std::vector<std::string> n{
          "tmp_corner", "tmp_vertex", "tmp_plane", "dp_total", "flux"};
        if (n_pores > 1)
          for (const std::string column : {"tmp_plane_", "flux_"})
            for (unsigned int k = 1; k <= n_pores; ++k)
              n.push_back(column + std::to_string(k));
        return n;
      }

      std::vector<double>
      values(const FlowDiagnostics<dim> &d) const override
      {
        const Domain<dim> &domain = d.get_domain();
        const auto         probes = domain.corner_probe_points(
          d.parameters().corner_probe_distance / domain.scaling().length);
        const auto corners = domain.pore_corners();
        // Each pore's planes: tmp_plane_k, flux_k (through its inlet
        // plane). With several pores, tmp_plane is their mean weighted by
        // the pore widths (over the pores with fluid on both planes) and
        // flux their sum.
        std::vector<double> tmp, flux;
        double              weighted = 0, weights = 0, total = 0;
        for (const PoreSpan &pore : domain.pores)
        {
          const auto in
            = d.plane_mean_pressure_and_flux(domain.x0, pore.lower, pore.upper);
          const auto out
            = d.plane_mean_pressure_and_flux(domain.x1, pore.lower, pore.upper);
          tmp.push_back(in.first - out.first);
          flux.push_back(in.second);
          total += in.second;
          if (std::isfinite(tmp.back()))
          {
            weighted += pore.width() * tmp.back();
            weights += pore.width();
          }
        }
        const double        tmp_plane = n_pores == 1 ? tmp[0]
                                        : weights > 0
                                          ? weighted / weights
                                          : std::numeric_limits<double>::quiet_NaN();
        std::vector<double> v{d.pressure_at(probes[0])
                                - d.pressure_at(probes[1]),
                              d.pressure_at(corners[0])
                                - d.pressure_at(corners[2]),
                              tmp_plane,
                              d.total_pressure_drop(),
                              total};
        if (n_pores > 1)
        {
          v.insert(v.end(), tmp.begin(), tmp.end());
          v.insert(v.end(), flux.begin(), flux.end());
        }
        return v;
      }

    private:
      unsigned int n_pores = 1;
    };

  } // namespace

  PERMEATE_REGISTER_POSTPROCESSOR(
    PoreDiagnostics,
    "pore",
    "tmp_corner, tmp_vertex (first pore), tmp_plane [Pa], dp_total [Pa], "
    "flux [m^2/s] (membrane pore); with several pores also tmp_plane_k and "
    "flux_k of each pore k = 1 .. N (tmp_plane their width-weighted mean, "
    "flux their sum)")
} // namespace permeate
