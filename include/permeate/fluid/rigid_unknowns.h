// The rigid unknowns of the free immersed bodies and their rows of the flow
// solver's bordered system (source/fluid/rigid_unknowns.cc):
//
//   [ K    B ] [ du ]   [ f ]
//   [ B^T  D ] [ dW ] = [ g ],
//
// K the fluid operator, W the bodies' velocities and spins (dim + 1 per
// free body in 2D), B their coupling columns (the Nitsche terms of the
// surface, source/fluid/nitsche_surface.cc), D the rigid block (the
// Nitsche penalty's and the inertia's part, the contact penalty) and g the
// bodies' momentum residual. This class owns W, g, D and B, adds the rows'
// inertia and external forces, imposes the DEM's contact constraints and
// eliminates dW by the Schur complement of D with the factorised K. The
// fluid terms that fill g, D and B are the immersed assembly's.
#pragma once

#include <permeate/fluid/direct_factorization.h>
#include <permeate/fluid/immersed_boundary.h>
#include <permeate/fluid/time_derivative.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <functional>
#include <utility>
#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    /// zeta_c(x): the rigid motion of unknown c of a body with centre X in
    /// 2D: translation e_0, e_1 and rotation e_z x (x - X).
    template <int dim>
    dealii::Tensor<1, dim>
    rigid_mode(const unsigned int c, const dealii::Tensor<1, dim> &r)
    {
      // (Immersed disks only: Parameters::validate() refuses particles in
      // 3D.)
      AssertThrow(dim == 2, dealii::ExcNotImplemented("rigid modes in 3D"));
      dealii::Tensor<1, dim> z;
      if (c < dim)
        z[c] = 1;
      else
      {
        z[0] = -r[1];
        z[1] = r[0];
      }
      return z;
    }

    constexpr unsigned int rigid_modes = 3; // 2D: V_x, V_y, omega
  }                                         // namespace fluid_internal

  template <int dim>
  class RigidUnknowns
  {
  public:
    using Bodies         = std::vector<ImmersedBody<dim>>;
    using BlockVector    = dealii::TrilinosWrappers::MPI::BlockVector;
    using TrilinosVector = dealii::TrilinosWrappers::MPI::Vector;
    /// A block vector of the DoF handler's numbering into the direct
    /// solver's one (FlowSpace::to_monolithic()).
    using ToMonolithic
      = std::function<void(const BlockVector &, TrilinosVector &)>;

    /// One unknown per velocity component and one for the spin of every
    /// free body of @p bodies, started from the velocities the coupling
    /// gives (the last step's, or a prediction); no update yet.
    void
    reset(const Bodies &bodies);

    /// The number of unknowns (0: no free body).
    unsigned int
    size() const
    {
      return values_.size();
    }
    bool
    empty() const
    {
      return values_.empty();
    }
    /// The index of body @p b's first unknown, or -1 (prescribed motion).
    int
    first(unsigned int b) const
    {
      return index.empty() ? -1 : index[b];
    }
    /// The rigid velocity and spin of body @p b: its unknowns when it moves
    /// freely, else its prescribed motion.
    std::pair<dealii::Tensor<1, dim>, double>
    motion(const ImmersedBody<dim> &body, unsigned int b) const;

    /// W, the current values (a Newton iterate saves and restores them).
    const std::vector<double> &
    values() const
    {
      return values_;
    }
    void
    set_values(const std::vector<double> &w)
    {
      values_ = w;
    }
    /// W += dW, the update of the last solve.
    void
    apply_update();

    /// Before an assembly: g = 0; with @p with_matrix D = 0, and with
    /// @p with_columns the columns B (on @p owned_partitioning) too.
    void
    start_assembly(bool                                 with_matrix,
                   bool                                 with_columns,
                   const std::vector<dealii::IndexSet> &owned_partitioning,
                   MPI_Comm                             comm);
    /// -g (the fluid's force and torque on the bodies), filled by the
    /// immersed assembly.
    std::vector<double> &
    residual()
    {
      return residual_;
    }
    const std::vector<double> &
    residual() const
    {
      return residual_;
    }
    /// D, filled by the immersed assembly.
    dealii::FullMatrix<double> &
    block()
    {
      return block_;
    }
    const dealii::FullMatrix<double> &
    block() const
    {
      return block_;
    }
    /// Column k of B as the assembly accumulates it (DoF-handler
    /// numbering), when start_assembly() was asked for the columns.
    BlockVector &
    column_assembly(unsigned int k)
    {
      return column_assembly_[k];
    }

    /// After the fluid's assembly: the contributions of all processes
    /// summed; the inertia M (a0 W + a1 W^n + a2 W^{n-1}) / dt (none when
    /// steady: the force balance) and the external forces of the free
    /// bodies; the contact constraints (see the definition). With
    /// @p with_matrix for D too.
    void
    finish_rows(const Bodies         &bodies,
                const TimeDerivative &time,
                bool                  with_matrix,
                MPI_Comm              comm);
    /// The assembled columns B in the direct solver's numbering; the Schur
    /// complement is then out of date.
    void
    finish_columns(const ToMonolithic     &to_monolithic,
                   const dealii::IndexSet &locally_owned_dofs,
                   MPI_Comm                comm);

    /// On entry x = K^-1 f; on exit the fluid part of the bordered system's
    /// solution, with dW in update(). The Schur complement (D - B^T K^-1
    /// B)^-1 and K^-1 B are built with @p k_inverse when out of date.
    void
    eliminate(TrilinosVector            &x,
              const DirectFactorization &k_inverse,
              const Bodies              &bodies,
              const dealii::IndexSet    &locally_owned_dofs,
              MPI_Comm                   comm,
              dealii::TimerOutput       &timer);
    /// K was factorised anew: the Schur complement is out of date.
    void
    invalidate_schur()
    {
      schur_valid = false;
    }

    /// dW of the last solve (the local-update solver sets it through this).
    std::vector<double> &
    update()
    {
      return update_;
    }

    /// @p v (over the unknowns) without its components along the normals
    /// the contacts of @p bodies constrain.
    void
    project_onto_allowed_motions(const Bodies        &bodies,
                                 std::vector<double> &v) const;

  private:
    /// Orthonormal rows of the contact constraints over the unknowns
    /// (empty: none).
    std::vector<dealii::Vector<double>>
    contact_constraint_basis(const Bodies &bodies) const;
    /// The contact constraints on the rows: projected residual, penalised
    /// D.
    void
    add_contact_constraints(const Bodies &bodies, bool with_matrix);

    /// For body b, the index of its first unknown, or -1.
    std::vector<int>           index;
    std::vector<double>        values_, residual_, update_;
    dealii::FullMatrix<double> block_;
    /// B as assembled, in the direct solver's numbering, K^-1 B, and the
    /// inverse Schur complement (built with each factorisation).
    std::vector<BlockVector>    column_assembly_;
    std::vector<TrilinosVector> columns, k_inverse_columns;
    dealii::FullMatrix<double>  schur_inverse;
    bool                        schur_valid = false;
  };
} // namespace permeate
