// Small sparse objects on a few global indices, the same on every process:
// the change of the flow operator near the immersed bodies and the bodies'
// coupling columns (source/fluid/local_update_solver.cc). They are assembled
// from the locally owned cells of each process, then merged in a fixed
// order (process by process, each in the order of assembly), so that the
// result is the same on every process and from run to run.
//
// Why not a distributed Trilinos matrix: its pattern spans all rows of
// the mesh, and rebuilding it whenever a body moves into new cells (nearly
// every step at d/h = 4) cost O(n) per step; these objects cost O(entries).
#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/types.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    using size_type = dealii::types::global_dof_index;

    /// A sparse matrix in global numbering, collected by
    /// AffineConstraints::distribute_local_to_global (add()) on each process
    /// and merged by compress(). Entries in constrained rows are dropped (the
    /// change keeps the particle-free operator's diagonal there; a
    /// constrained DoF's value comes from its constraint).
    class ReplicatedSparseMatrix
    {
    public:
      using value_type = double;
      // Polymorphic only because AffineConstraints' implementation tests
      // its matrix argument with a dynamic_cast.
      virtual ~ReplicatedSparseMatrix() = default;
      /// Start over for a global size @p n; the rows that @p constraints
      /// constrain are not collected.
      void
      reinit(size_type                                n,
             const dealii::AffineConstraints<double> *constraints = nullptr);

      // The interface AffineConstraints::distribute_local_to_global needs.
      size_type
      m() const
      {
        return size;
      }
      size_type
      n() const
      {
        return size;
      }
      void
      add(size_type row, size_type col, double value);
      void
      add(size_type        row,
          size_type        n_cols,
          const size_type *cols,
          const double    *values,
          bool             elide_zero_values      = true,
          bool             col_indices_are_sorted = false);

      /// Merge the contributions of all processes (collective); afterwards
      /// the CSR arrays below are the same on every process.
      void
      compress(MPI_Comm comm);

      /// After compress(): the rows with entries (sorted), their start into
      /// the entries, the entries' columns (positions in column_set()) and
      /// values.
      std::vector<size_type>    rows;
      std::vector<unsigned int> row_start;
      std::vector<unsigned int> column_position;
      std::vector<double>       values;
      /// The sorted set of columns of any entry.
      std::vector<size_type> column_set;

      bool
      empty() const
      {
        return rows.empty();
      }

    private:
      size_type                                size        = 0;
      const dealii::AffineConstraints<double> *constrained = nullptr;
      // Collected triplets of this process.
      std::vector<size_type> t_row, t_col;
      std::vector<double>    t_value;
    };

    /// The values of a distributed vector at a sorted list of global
    /// indices, on every process; and the way back (each index is owned by
    /// exactly one process, so the gather is a sum with zeros from the
    /// others: exact and deterministic).
    class ReplicatedIndices
    {
    public:
      /// @p indices sorted; @p owned the locally owned set of the vectors
      /// used with this object.
      void
      reinit(const std::vector<size_type> &indices,
             const dealii::IndexSet       &owned,
             MPI_Comm                      comm);

      const std::vector<size_type> &
      indices() const
      {
        return global;
      }
      std::size_t
      size() const
      {
        return global.size();
      }

      /// values[k] = x(indices()[k]) on every process (collective).
      void
      gather(const dealii::TrilinosWrappers::MPI::Vector &x,
             std::vector<double>                         &values) const;
      /// x(indices()[k]) += factor values[k] for the owned indices.
      void
      add_to(dealii::TrilinosWrappers::MPI::Vector &x,
             const std::vector<double>             &values,
             double                                 factor = 1.) const;

    private:
      std::vector<size_type>    global;
      std::vector<unsigned int> owned_position; ///< into global
      std::vector<int>          local_index;    ///< Epetra local index
      MPI_Comm                  comm = MPI_COMM_NULL;
    };
  } // namespace fluid_internal
} // namespace permeate
