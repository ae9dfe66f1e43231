// Postprocessor `capture' (named in `Output/Postprocessors'; membrane pore
// scenes with particles): where the particles are relative to the
// membrane, and how much of each pore's inlet section they leave open, the
// quantities of clogging and capture statistics (issue 18).
//
//   particles_suspended, particles_at_face, particles_passed
//                      the numbers of particles (bodies, not periodic
//                      images) in each place of Domain::place_of
//                      (include/permeate/geometry/domain.h): upstream in
//                      the suspension, resting at the membrane's upstream
//                      face, downstream of the membrane (not yet removed
//                      at the outlet);
//   particles_in_pore_k  the number in pore k = 1 .. N (its disk meets the
//                      pore's slit);
//   particles_at_rest  the number, not passed, slower than `Output/capture/
//                      Rest speed' (captured: held at the face, in a pore
//                      entrance or against other particles);
//   open_fraction_k    the fraction of pore k's inlet plane x = x0,
//                      y0_k < y < y1_k, not covered by a particle (1: open,
//                      0: closed), from the cut geometry's fluid intervals.
// Counts have no unit (written as doubles like every column of
// time_series.csv); the open fraction neither.
#include <permeate/core/input_error.h>
#include <permeate/postprocess/flow_diagnostics.h>

#include <cmath>

namespace permeate
{
  namespace
  {
    template <int dim>
    class Capture : public FlowPostprocessor<dim>
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Rest speed",
                          "1e-3",
                          dealii::Patterns::Double(0),
                          "A particle (not passed) slower than this [m/s], "
                          "> 0, counts as at rest (particles_at_rest). "
                          "Default: 1e-3 of the paper's 1 m/s.");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const PostprocessorScene &s)
      {
        n_pores    = s.n_pores;
        rest_speed = prm.get_double("Rest speed");
        if (!(rest_speed > 0))
          input::fail("Output/capture/Rest speed", "must be > 0 m/s");
      }

      static std::string
      refuses(const PostprocessorScene &s)
      {
        return needs_particles_at_a_membrane(s);
      }

      std::vector<std::string>
      names() const override
      {
        std::vector<std::string> n{"particles_suspended",
                                   "particles_at_face",
                                   "particles_passed",
                                   "particles_at_rest"};
        for (unsigned int k = 1; k <= n_pores; ++k)
          n.push_back("particles_in_pore_" + std::to_string(k));
        for (unsigned int k = 1; k <= n_pores; ++k)
          n.push_back("open_fraction_" + std::to_string(k));
        return n;
      }

      std::vector<double>
      values(const FlowDiagnostics<dim> &d) const override
      {
        const Domain<dim>  &domain   = d.get_domain();
        const auto         *immersed = d.get_solver().get_immersed_boundary();
        const auto         &states   = d.get_solver().immersed_body_states();
        std::vector<double> v(4 + 2 * n_pores, 0.);
        if (immersed != nullptr)
        {
          const auto  &bodies = immersed->bodies();
          const double slow   = rest_speed / domain.scaling().velocity;
          for (unsigned int b = 0; b < bodies.size(); ++b)
          {
            const auto [place, pore]
              = domain.place_of(bodies[b].centre, bodies[b].radius);
            switch (place)
            {
              case ParticlePlace::suspended:
                v[0] += 1;
                break;
              case ParticlePlace::at_face:
                v[1] += 1;
                break;
              case ParticlePlace::passed:
                v[2] += 1;
                break;
              case ParticlePlace::in_pore:
                v[3 + pore] += 1;
                break;
            }
            const auto &u
              = b < states.size() ? states[b].velocity : bodies[b].velocity;
            if (place != ParticlePlace::passed && u.norm() < slow)
              v[3] += 1;
          }
        }
        for (unsigned int k = 0; k < n_pores; ++k)
        {
          const PoreSpan &pore = domain.pores[k];
          double          open = pore.width();
          if (immersed != nullptr)
          {
            open = 0;
            for (const auto &[lo, hi] : immersed->fluid_intervals(
                   0, domain.x0, pore.lower, pore.upper))
              open += hi - lo;
          }
          v[4 + n_pores + k] = open / pore.width();
        }
        return v;
      }

    private:
      unsigned int n_pores    = 1;
      double       rest_speed = 1e-3; // [m/s]
    };

  } // namespace

  PERMEATE_REGISTER_POSTPROCESSOR(
    Capture,
    "capture",
    "particles_suspended, particles_at_face, particles_passed, "
    "particles_at_rest, particles_in_pore_k, open_fraction_k of each pore "
    "k = 1 .. N (no unit; membrane pore with particles)")
} // namespace permeate
