// The ghost penalty of the immersed boundary: the faces that carry it and
// its assembly (source/fluid/ghost_penalty.cc, where the terms are
// defined). Built by the flow solver only when the scene has immersed
// bodies.
#pragma once

#include <permeate/fluid/flow_space.h>
#include <permeate/fluid/immersed_boundary.h>
#include <permeate/fluid/time_derivative.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include "replicated_sparse.h"

#include <array>
#include <map>
#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    /// The cell size h of the Nitsche and ghost penalties: the shortest
    /// edge.
    template <typename CellIterator>
    double
    mesh_size(const CellIterator &cell)
    {
      constexpr int dim = CellIterator::AccessorType::dimension;
      double        h   = cell->extent_in_direction(0);
      for (unsigned int d = 1; d < dim; ++d)
        h = std::min(h, cell->extent_in_direction(d));
      return h;
    }

    template <int dim>
    class GhostPenalty
    {
    public:
      using CellIterator = FlowCell<dim>;

      /// An interior face between two active cells (not inactive), at least
      /// one of them cut or extension (or, with a band, near a surface).
      struct Face
      {
        CellIterator cell, neighbor;
        unsigned int face, subface, neighbor_face, neighbor_subface;
        double       weight = 1; ///< of the penalty (ImmersedBoundary)
      };

      /// What one assembly reads: the discretisation, the coefficients,
      /// the current solution and its time levels.
      struct Input
      {
        const dealii::Mapping<dim>              &mapping;
        const dealii::FiniteElement<dim>        &fe;
        const dealii::AffineConstraints<double> &constraints;
        double                                   nu;
        /// gamma_u, gamma_p (`Particles/Coupling/Ghost penalty ...').
        double         gamma_velocity, gamma_pressure;
        TimeDerivative time;
        /// u^{n+1} (the iterate), u^n and the history level u~.
        const BlockVector &solution, &old_solution, &history;
      };

      /// The faces of @p geometry on the locally owned cells, each face
      /// once over all ranks (from the finer side, else from the lower
      /// index or rank). Returns whether the set changed on any rank
      /// (collective).
      bool
      find_faces(const dealii::DoFHandler<dim> &dof_handler,
                 const ImmersedBoundary<dim>   &geometry,
                 MPI_Comm                       comm);
      /// No faces (a new mesh).
      void
      clear()
      {
        faces_.clear();
        keys.clear();
        face_matrices.clear();
      }
      const std::vector<Face> &
      faces() const
      {
        return faces_;
      }

      /// The couplings of the faces' two cells into @p pattern.
      void
      add_to_pattern(const dealii::AffineConstraints<double>   &constraints,
                     dealii::TrilinosWrappers::SparsityPattern &pattern,
                     unsigned int dofs_per_cell) const;

      /// The penalty's residual into @p rhs and its matrix into @p matrix
      /// and @p change (each when not null).
      void
      assemble(const Input                            &in,
               dealii::TrilinosWrappers::SparseMatrix *matrix,
               ReplicatedSparseMatrix                 *change,
               BlockVector                            &rhs) const;

    private:
      std::vector<Face> faces_;
      /// (level, index, face) of the faces, to tell whether they changed.
      std::vector<std::array<int, 3>> keys;

      /// The matrices of a face, which depend on its cells and the
      /// coefficients only, not on where the surface cuts them: kept for
      /// the faces of the last assembly, so that a body moving by a fraction
      /// of a cell per step recomputes only the faces it newly reaches (the
      /// third derivatives of the shape functions on both cells are the
      /// cost).
      struct FaceMatrices
      {
        double sv, sm, sp; ///< the scales they were computed with
        std::vector<dealii::types::global_dof_index> indices;
        dealii::FullMatrix<double>                   A, M;
      };
      /// Keyed by (level, index, face, subface) of the face's cell.
      mutable std::map<std::array<int, 4>, FaceMatrices> face_matrices;
    };
  } // namespace fluid_internal
} // namespace permeate
