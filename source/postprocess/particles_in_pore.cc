// Postprocessor `particles in pore' (named in `Output/Postprocessors'): the
// number of particles inside the membrane pores, the quantity the clogging
// statistics of a filtration run count.
//
//   particles_in_pore  the number of particles (bodies, not periodic images)
//                      in a pore, a slit x0 <= x <= x1, y0 <= y <= y1
//                      between the membrane faces x0, x1 and the walls y0,
//                      y1 of one of the pores (geometry/domain.h), by
//                      `Output/particles in pore/Criterion':
//                        overlap  the disk of radius r and centre c meets
//                                 the slit: |c - P(c)| < r, P the nearest
//                                 point of the slit (from the moment the
//                                 particle's front reaches the inlet plane
//                                 until its back leaves the outlet plane);
//                        centre   c lies in the slit.
//                      A number (no unit), written as a double like every
//                      column of time_series.csv.
#include <permeate/postprocess/flow_diagnostics.h>

#include <algorithm>

namespace permeate
{
  namespace
  {
    template <int dim>
    class ParticlesInPore : public FlowPostprocessor<dim>
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Criterion",
                          "overlap",
                          dealii::Patterns::Selection("overlap|centre"),
                          "When a particle counts as in the pore: overlap "
                          "(its disk meets the slit between the membrane "
                          "faces and the pore walls) or centre (its centre "
                          "lies in the slit).");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const PostprocessorScene &)
      {
        by_centre = prm.get("Criterion") == "centre";
      }

      static std::string
      refuses(const PostprocessorScene &s)
      {
        return needs_particles_at_a_membrane(s);
      }

      std::vector<std::string>
      names() const override
      {
        return {"particles_in_pore"};
      }

      std::vector<double>
      values(const FlowDiagnostics<dim> &d) const override
      {
        const Domain<dim> &domain   = d.get_domain();
        const auto        *immersed = d.get_solver().get_immersed_boundary();
        unsigned int       count    = 0;
        if (immersed != nullptr)
          for (const auto &body : immersed->bodies())
          {
            // Non-dimensional coordinates, as the domain's.
            const double x = body.centre[0], y = body.centre[1];
            const double px = std::clamp(x, domain.x0, domain.x1);
            bool         in = false;
            for (const PoreSpan &pore : domain.pores)
            {
              const double py = std::clamp(y, pore.lower, pore.upper);
              const double distance2
                = (x - px) * (x - px) + (y - py) * (y - py);
              in = in
                   || (by_centre ? distance2 == 0
                                 : distance2 < body.radius * body.radius);
            }
            if (in)
              ++count;
          }
        return {static_cast<double>(count)};
      }

    private:
      bool by_centre = false;
    };

  } // namespace

  PERMEATE_REGISTER_POSTPROCESSOR(ParticlesInPore,
                                  "particles in pore",
                                  "particles_in_pore: the number of particles "
                                  "in the membrane pore (no unit)")
} // namespace permeate
