// The rigid unknowns of the free immersed bodies: their rows of the flow
// solver's bordered system, the contact constraints on their normal
// velocities, and their elimination by a Schur complement with the
// factorised fluid operator; see include/permeate/fluid/rigid_unknowns.h.
#include <permeate/fluid/rigid_unknowns.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>

namespace permeate
{
  using namespace dealii;

  using fluid_internal::rigid_modes;

  template <int dim>
  void
  RigidUnknowns<dim>::reset(const Bodies &bodies)
  {
    index.assign(bodies.size(), -1);
    values_.clear();
    update_.clear();
    for (unsigned int b = 0; b < bodies.size(); ++b)
      if (bodies[b].free)
      {
        index[b] = values_.size();
        for (unsigned int d = 0; d < dim; ++d)
          values_.push_back(bodies[b].velocity[d]);
        values_.push_back(bodies[b].spin);
      }
  }

  template <int dim>
  std::pair<Tensor<1, dim>, double>
  RigidUnknowns<dim>::motion(const ImmersedBody<dim> &body,
                             const unsigned int       b) const
  {
    const int k = first(b);
    if (k < 0)
      return {body.velocity, body.spin};
    Tensor<1, dim> velocity;
    for (unsigned int d = 0; d < dim; ++d)
      velocity[d] = values_[k + d];
    return {velocity, values_[k + dim]};
  }

  template <int dim>
  void
  RigidUnknowns<dim>::apply_update()
  {
    for (unsigned int k = 0; k < update_.size(); ++k)
      values_[k] += update_[k];
  }

  template <int dim>
  void
  RigidUnknowns<dim>::start_assembly(
    const bool                   with_matrix,
    const bool                   with_columns,
    const std::vector<IndexSet> &owned_partitioning,
    const MPI_Comm               comm)
  {
    const unsigned int n = size();
    residual_.assign(n, 0.);
    if (!with_matrix)
      return;
    block_.reinit(n, n);
    if (!with_columns)
      return;
    column_assembly_.resize(n);
    for (auto &c : column_assembly_)
    {
      c.reinit(owned_partitioning, comm);
      c = 0;
    }
  }

  template <int dim>
  void
  RigidUnknowns<dim>::finish_rows(const Bodies         &bodies,
                                  const TimeDerivative &time,
                                  const bool            with_matrix,
                                  const MPI_Comm        comm)
  {
    if (empty())
      return;
    Utilities::MPI::sum(residual_, comm, residual_);
    if (with_matrix)
    {
      std::vector<double> entries(block_.begin(), block_.end());
      Utilities::MPI::sum(entries, comm, entries);
      std::copy(entries.begin(), entries.end(), block_.begin());
    }
    // Inertia and the other forces: M (a0 W + a1 W^n + a2 W^{n-1}) / dt
    // - F_ext (steady: - F_ext, the force balance).
    for (unsigned int b = 0; b < bodies.size(); ++b)
    {
      const int k0 = first(b);
      if (k0 < 0)
        continue;
      const auto &B = bodies[b];
      for (unsigned int l = 0; l < rigid_modes; ++l)
      {
        const bool   spin = l == dim;
        const double M    = spin ? B.inertia : B.mass;
        const double W    = values_[k0 + l];
        const double W1   = spin ? B.spin_old : B.velocity_old[l];
        const double W2   = spin ? B.spin_older : B.velocity_older[l];
        const double Fext = spin ? B.external_torque : B.external_force[l];
        double       R    = -Fext;
        if (!time.steady)
        {
          R += M * (time.a[0] * W + time.a[1] * W1 + time.a[2] * W2) / time.dt;
          if (with_matrix)
            block_(k0 + l, k0 + l) += M * time.a[0] / time.dt;
        }
        residual_[k0 + l] -= R;
      }
    }
    add_contact_constraints(bodies, with_matrix);
  }

  template <int dim>
  void
  RigidUnknowns<dim>::finish_columns(const ToMonolithic &to_monolithic,
                                     const IndexSet     &locally_owned_dofs,
                                     const MPI_Comm      comm)
  {
    const unsigned int n = size();
    columns.resize(n);
    for (unsigned int k = 0; k < n; ++k)
    {
      column_assembly_[k].compress(VectorOperation::add);
      columns[k].reinit(locally_owned_dofs, comm);
      to_monolithic(column_assembly_[k], columns[k]);
    }
    schur_valid = false;
  }

  template <int dim>
  std::vector<Vector<double>>
  RigidUnknowns<dim>::contact_constraint_basis(const Bodies &bodies) const
  {
    // The rows of the constraint C W = c over the rigid unknowns: for a
    // contact of body b with normal n, n on b's velocity (and -n on a free
    // partner's). Orthonormalised (modified Gram-Schmidt; a row dependent
    // on the earlier ones, e.g. a second contact along the same normal, is
    // dropped), so that the projection onto the allowed motions is
    // P = I - sum_i q_i q_i^T.
    std::vector<Vector<double>> basis;
    const unsigned int          n = size();
    for (unsigned int b = 0; b < bodies.size(); ++b)
    {
      const int k0 = first(b);
      if (k0 < 0)
        continue;
      for (const auto &c : bodies[b].contacts)
      {
        Vector<double> row(n);
        const int      partner = c.partner >= 0 ? index[c.partner] : -1;
        for (unsigned int d = 0; d < dim; ++d)
        {
          row(k0 + d) = c.normal[d];
          if (partner >= 0)
            row(partner + d) = -c.normal[d];
        }
        const double norm0 = row.l2_norm();
        for (const auto &q : basis)
          row.add(-(q * row), q);
        const double norm = row.l2_norm();
        if (norm > 1e-6 * norm0)
        {
          row /= norm;
          basis.push_back(row);
        }
      }
    }
    return basis;
  }

  template <int dim>
  void
  RigidUnknowns<dim>::project_onto_allowed_motions(const Bodies        &bodies,
                                                   std::vector<double> &v) const
  {
    // v <- P v, P = I - sum q q^T: removes the components along the
    // constrained normals (of a residual: the contact's reaction, which the
    // DEM carries; of an update: its violation of the constraint).
    const auto basis = contact_constraint_basis(bodies);
    for (const auto &q : basis)
    {
      double dot = 0;
      for (unsigned int k = 0; k < v.size(); ++k)
        dot += q(k) * v[k];
      for (unsigned int k = 0; k < v.size(); ++k)
        v[k] -= dot * q(k);
    }
  }

  template <int dim>
  void
  RigidUnknowns<dim>::add_contact_constraints(const Bodies &bodies,
                                              const bool    with_matrix)
  {
    // A free body in DEM contact (ImmersedBody::contacts): the normal
    // component of its velocity relative to the partner is the DEM's
    // (C W = c); the components the contact does not constrain (sliding,
    // rolling, spin) stay unknowns of this solve, so that the fluid's
    // resistance acts on them implicitly. Why: the stiff contact is
    // resolved in the DEM's sub-steps with the hydrodynamic force of the
    // last step held, and only the DEM knows that the body cannot move
    // into the wall or the other body. (Imposing the DEM's whole velocity
    // instead -- explicit coupling -- is unstable once the fluid's
    // resistance C over a step exceeds twice the mass, C dt > 2 M: two
    // particles held in the pore by the walls oscillated from 12 to -80
    // to 510 m/s in three steps.)
    // The constraint as a Lagrange multiplier would be exact; here the
    // reaction is eliminated instead: the momentum residual is projected
    // onto the allowed motions (its normal part is the contact reaction,
    // whatever it takes), the Jacobian gets the penalty kappa C^T C (kappa
    // 1e8 times the largest entry of the rigid block: the update then
    // violates C dW = 0 by ~1e-8), and the update is projected exactly
    // (eliminate(), LocalUpdateSolver::solve()). The
    // initial rigid unknowns are the DEM's velocities, which satisfy the
    // constraint: so do all iterates.
    const auto basis = contact_constraint_basis(bodies);
    if (basis.empty())
      return;
    project_onto_allowed_motions(bodies, residual_);
    if (!with_matrix)
      return;
    double scale = 1;
    for (unsigned int k = 0; k < block_.m(); ++k)
      scale = std::max(scale, std::abs(block_(k, k)));
    const double kappa = 1e8 * scale;
    for (const auto &q : basis)
      for (unsigned int k = 0; k < q.size(); ++k)
        if (q(k) != 0)
          for (unsigned int l = 0; l < q.size(); ++l)
            block_(k, l) += kappa * q(k) * q(l);
  }

  template <int dim>
  void
  RigidUnknowns<dim>::eliminate(TrilinosVector            &x,
                                const DirectFactorization &k_inverse,
                                const Bodies              &bodies,
                                const IndexSet            &locally_owned_dofs,
                                const MPI_Comm             comm,
                                TimerOutput               &timer)
  {
    // x = K^-1 f on entry; the Schur complement of the rigid unknowns is
    // built with each factorisation (one back-substitution per unknown).
    const unsigned int n = size();
    if (!schur_valid)
    {
      TimerOutput::Scope t(timer, "rigid-body Schur complement");
      k_inverse_columns.resize(n);
      FullMatrix<double> S(block_);
      for (unsigned int k = 0; k < n; ++k)
      {
        k_inverse_columns[k].reinit(locally_owned_dofs, comm);
        k_inverse.solve(k_inverse_columns[k], columns[k]);
      }
      for (unsigned int l = 0; l < n; ++l)
        for (unsigned int k = 0; k < n; ++k)
          S(l, k) -= columns[l] * k_inverse_columns[k];
      schur_inverse.reinit(n, n);
      schur_inverse.invert(S);
      schur_valid = true;
    }
    Vector<double> g(n), dW(n);
    for (unsigned int l = 0; l < n; ++l)
      g(l) = residual_[l] - columns[l] * x;
    schur_inverse.vmult(dW, g);
    for (unsigned int k = 0; k < n; ++k)
      x.add(-dW(k), k_inverse_columns[k]);
    update_.assign(dW.begin(), dW.end());
    project_onto_allowed_motions(bodies, update_); // contact constraints
  }

  template class RigidUnknowns<2>;
  template class RigidUnknowns<3>;
} // namespace permeate
