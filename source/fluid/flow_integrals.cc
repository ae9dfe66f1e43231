// Integrals of the flow solution: boundary forces, the rigid motion
// functional, the manufactured-solution errors and the energy budget; see
// include/permeate/fluid/flow_integrals.h.
#include <permeate/fluid/flow_integrals.h>

#include "flow_assembler.h"
#include "solver_internals.h"

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/distributed/solution_transfer.h>

#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/numerics/error_estimator.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace permeate
{
  using namespace dealii;

  namespace
  {
    /// The manufactured solution as a (dim+1)-component function, for
    /// error norms.
    template <int dim>
    class ExactSolution : public Function<dim>
    {
    public:
      ExactSolution(const ManufacturedSolution<dim> &exact, const double t)
          : Function<dim>(dim + 1, t)
          , exact(exact)
      {
      }
      double
      value(const Point<dim> &p, const unsigned int c) const override
      {
        return c < dim ? exact.velocity(p, this->get_time())[c]
                       : exact.pressure(p, this->get_time());
      }
      Tensor<1, dim>
      gradient(const Point<dim> &p, const unsigned int c) const override
      {
        if (c == dim)
          return Tensor<1, dim>();
        return exact.velocity_gradient(p, this->get_time())[c];
      }

    private:
      const ManufacturedSolution<dim> &exact;
    };
  } // namespace

  template <int dim>
  Tensor<1, dim>
  FlowIntegrals<dim>::boundary_force(const types::boundary_id id) const
  {
    // F.e_d = -R(u; w_d) with the test field w_d = e_d on the boundary: the
    // functional of the unit translations.
    Tensor<1, dim> force;
    for (unsigned int d = 0; d < dim; ++d)
    {
      RigidMotion<dim> translation;
      translation.velocity[d] = 1;
      force[d]                = rigid_motion_functional(id, translation);
    }
    return force;
  }

  template <int dim>
  double
  FlowIntegrals<dim>::rigid_motion_functional(
    const types::boundary_id id,
    const RigidMotion<dim>  &motion) const
  {
    // -R(u; w) with the test field w equal to the rigid motion on the
    // boundary and zero elsewhere, kept conforming across hanging nodes.
    AffineConstraints<double> hanging;
    hanging.reinit(flow.space.locally_relevant_dofs);
    DoFTools::make_hanging_node_constraints(flow.space.dof_handler, hanging);
    hanging.close();
    std::map<types::global_dof_index, double> values;
    VectorTools::interpolate_boundary_values(
      *flow.space.mapping,
      flow.space.dof_handler,
      id,
      fluid_internal::RigidVelocity<dim>(motion),
      values,
      flow.space.fe->component_mask(FEValuesExtractors::Vector(0)));
    BlockVector owned(flow.space.owned_partitioning, flow.comm);
    for (const auto &[i, v] : values)
      if (flow.space.locally_owned_dofs.is_element(i))
        owned(i) = v;
    owned.compress(VectorOperation::insert);
    hanging.distribute(owned);
    BlockVector w(flow.space.owned_partitioning,
                  flow.space.relevant_partitioning,
                  flow.comm);
    w = owned;

    fluid_internal::CellScratch<dim> scratch(*flow.space.mapping,
                                             *flow.space.fe);
    const unsigned int               nd = flow.space.fe->n_dofs_per_cell();
    Vector<double>                   local_rhs(nd), local_w(nd);
    double                           result = 0;
    for (const auto &cell : flow.space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        cell->get_dof_values(w, local_w);
        if (local_w.linfty_norm() == 0)
          continue;
        flow.assembler->local_assemble(
          cell, scratch, nullptr, nullptr, nullptr, local_rhs);
        result += local_rhs * local_w; // local_rhs = -R_K
      }
    return Utilities::MPI::sum(result, flow.comm);
  }

  template <int dim>
  std::array<double, 3>
  FlowIntegrals<dim>::manufactured_errors() const
  {
    if (!flow.exact)
      return {{0, 0, 0}};
    const ExactSolution<dim>           exact_function(*flow.exact, flow.time);
    const QGauss<dim>                  quadrature(flow.space.fe->degree + 3);
    const ComponentSelectFunction<dim> velocity_mask(std::make_pair(0u, dim),
                                                     dim + 1);
    const ComponentSelectFunction<dim> pressure_mask(dim, dim + 1);
    Vector<float> cellwise(flow.space.triangulation.n_active_cells());
    const auto    norm = [&](const ComponentSelectFunction<dim> &mask,
                          const VectorTools::NormType         type)
    {
      VectorTools::integrate_difference(*flow.space.mapping,
                                        flow.space.dof_handler,
                                        flow.solution,
                                        exact_function,
                                        cellwise,
                                        quadrature,
                                        type,
                                        &mask);
      return VectorTools::compute_global_error(flow.space.triangulation,
                                               cellwise,
                                               type);
    };
    const std::array<double, 3> errors
      = {{norm(velocity_mask, VectorTools::L2_norm),
          norm(pressure_mask, VectorTools::L2_norm),
          norm(velocity_mask, VectorTools::H1_seminorm)}};
    return errors;
  }

  template <int dim>
  EnergyAndDivergence
  FlowIntegrals<dim>::energy_and_divergence() const
  {
    // Kinetic energy, dissipation and ||div u|| by quadrature; the weak
    // divergence r_i = (psi_i, div u) and the lumped mass m_i = (psi_i, 1)
    // of the pressure basis functions, assembled with the hanging-node
    // constraints so that r_i is the residual of the discrete mass
    // equation the solver satisfies.
    const QGauss<dim>                    quadrature(flow.space.fe->degree + 1);
    FEValues<dim>                        fv(*flow.space.mapping,
                     *flow.space.fe,
                     quadrature,
                     update_values | update_gradients | update_JxW_values);
    const FEValuesExtractors::Vector     velocities(0);
    const FEValuesExtractors::Scalar     pressure(dim);
    const unsigned int                   nd = flow.space.fe->n_dofs_per_cell();
    std::vector<Tensor<1, dim>>          u;
    std::vector<Tensor<2, dim>>          grad_u;
    std::vector<double>                  div_u;
    std::vector<types::global_dof_index> indices(nd);
    Vector<double>                       local_r(nd), local_m(nd);
    BlockVector r(flow.space.owned_partitioning, flow.comm),
      m(flow.space.owned_partitioning, flow.comm),
      near_body(flow.space.owned_partitioning, flow.comm);
    double sums[3] = {0, 0, 0};
    // With immersed bodies: over the fluid only (the field in extension
    // and inactive cells is not part of the physical system).
    std::unique_ptr<FEValues<dim>> cut_values;
    for (const auto &cell : flow.space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        const CellLocation location = flow.immersed
                                        ? flow.immersed->geometry.location(cell)
                                        : CellLocation::fluid;
        if (location != CellLocation::fluid)
        {
          // Pressure rows near a body also hold the Nitsche and ghost
          // penalty terms: (psi_i, div u) alone is not their residual.
          cell->get_dof_indices(indices);
          for (const auto i : indices)
            if (flow.space.locally_owned_dofs.is_element(i))
              near_body(i) = 1;
        }
        if (location == CellLocation::extension
            || location == CellLocation::inactive)
          continue;
        FEValues<dim> *f = &fv;
        if (location == CellLocation::cut)
        {
          cut_values = std::make_unique<FEValues<dim>>(
            *flow.space.mapping,
            *flow.space.fe,
            flow.immersed->geometry.cut_cell(cell).fluid,
            update_values | update_gradients | update_JxW_values);
          f = cut_values.get();
        }
        f->reinit(cell);
        const unsigned int nq = f->n_quadrature_points;
        u.resize(nq);
        grad_u.resize(nq);
        div_u.resize(nq);
        (*f)[velocities].get_function_values(flow.solution, u);
        (*f)[velocities].get_function_gradients(flow.solution, grad_u);
        (*f)[velocities].get_function_divergences(flow.solution, div_u);
        local_r = 0;
        local_m = 0;
        for (unsigned int q = 0; q < nq; ++q)
        {
          const double w = f->JxW(q);
          sums[0] += 0.5 * u[q].norm_square() * w;
          const SymmetricTensor<2, dim> e = symmetrize(grad_u[q]);
          sums[1] += 2 * flow.nu * (e * e) * w;
          sums[2] += div_u[q] * div_u[q] * w;
          for (unsigned int i = 0; i < nd; ++i)
            if (flow.space.fe->system_to_component_index(i).first == dim)
            {
              const double psi = (*f)[pressure].value(i, q);
              local_r[i] += psi * div_u[q] * w;
              local_m[i] += psi * w;
            }
        }
        cell->get_dof_indices(indices);
        flow.zero_constraints.distribute_local_to_global(local_r, indices, r);
        flow.zero_constraints.distribute_local_to_global(local_m, indices, m);
      }
    // ... and so do those of the ghost-penalty faces' cells.
    if (flow.immersed)
      for (const auto &g : flow.immersed->ghost_penalty.faces())
        for (const auto &c : {g.cell, g.neighbor})
        {
          c->get_dof_indices(indices);
          for (const auto i : indices)
            if (flow.space.locally_owned_dofs.is_element(i))
              near_body(i) = 1;
        }
    r.compress(VectorOperation::add);
    m.compress(VectorOperation::add);
    near_body.compress(VectorOperation::insert);
    double weak = 0;
    for (const auto i : r.block(1).locally_owned_elements())
      if (m.block(1)[i] > 0 && near_body.block(1)[i] == 0)
        weak = std::max(weak, std::abs(r.block(1)[i]) / m.block(1)[i]);
    Utilities::MPI::sum(sums, flow.comm, sums);
    EnergyAndDivergence e;
    e.kinetic_energy      = sums[0];
    e.dissipation         = sums[1];
    e.divergence_l2       = std::sqrt(sums[2]);
    e.weak_divergence_max = Utilities::MPI::max(weak, flow.comm);
    return e;
  }

  template class FlowIntegrals<2>;
  template class FlowIntegrals<3>;
} // namespace permeate
