// A sparse direct factorisation of a distributed Trilinos matrix: MUMPS
// through its own C interface (Amestoy, Duff, L'Excellent & Koster 2001,
// SIAM J. Matrix Anal. Appl. 23:15), or another Amesos package (KLU).
//
// Why not Amesos for MUMPS: every Amesos_Mumps solve rebuilds the maps
// that gather the right-hand side on the host (measured on the 29 645-DoF
// single-particle mesh: 13.7 ms a solve through Amesos, 9-10 ms through the
// C interface), the symbolic analysis cannot be kept across numeric
// factorisations of the same pattern, and the ordering is fixed by Amesos.
// Here the pattern's analysis (METIS nested dissection, ICNTL(7) = 5) is
// kept while the sparsity pattern is unchanged, and the gather/scatter maps
// of the vectors are built once.
//
// Reproducibility: MUMPS's parallel solve phase sums the contributions of
// the subtrees of other processes in the order the messages arrive, so two
// identical runs on two or more processes differ in the last digits (and
// the factorisation's order of contribution blocks too). `Fluid solver/
// Direct solver processes = first` (the default) runs the factorisation and
// the solves on the first process only (the matrix and the vectors gathered
// there): bit-identical on any number of processes, at the price of a
// serial direct solver.
#pragma once

#include <deal.II/base/mpi.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>
#include <vector>

namespace permeate
{
  class DirectFactorization
  {
  public:
    DirectFactorization();
    ~DirectFactorization();
    DirectFactorization(const DirectFactorization &) = delete;
    DirectFactorization &
    operator=(const DirectFactorization &)
      = delete;

    /// Factorise @p A (collective). @p package: "Amesos_Mumps" (MUMPS
    /// through its C interface) or another Amesos package ("Amesos_Klu").
    /// @p serial: MUMPS on the first process only (reproducible on any
    /// number of processes). The symbolic analysis of a previous call is
    /// reused when the sparsity pattern is the same.
    void
    initialize(const dealii::TrilinosWrappers::SparseMatrix &A,
               const std::string                            &package,
               bool                                          serial = false);

    /// The analysis of the next initialize() or initialize_transpose(), if
    /// it needs one (the first, or the sparsity pattern changed), takes the
    /// fill-reducing ordering @p other's last analysis computed (MUMPS
    /// only, ICNTL(7) = 1), if it was for a matrix of the same size,
    /// instead of computing one. For a matrix of the same pattern (another
    /// time-step coefficient, the transpose) it is the same ordering, and
    /// computing it is most of the analysis: on the 29 645-DoF pore mesh
    /// (2026-12-24) analysis and factorisation took 124 + 68 ms, and the
    /// analysis 36 ms with the ordering given (150 ms without in the same
    /// run, the other core busy). Any ordering gives a correct
    /// factorisation; a wrong one only costs fill.
    void
    use_ordering_of(const DirectFactorization &other);

    /// Factorise the transpose of @p A (MUMPS only): its inverse entries
    /// are the rows of A^-1.
    void
    initialize_transpose(const dealii::TrilinosWrappers::SparseMatrix &A,
                         bool serial = false);

    /// x = A^-1 b (collective); x and b distributed like A's rows.
    void
    solve(dealii::TrilinosWrappers::MPI::Vector       &x,
          const dealii::TrilinosWrappers::MPI::Vector &b) const;

    /// x = A^-1 b for a b with few nonzero entries, given on every process
    /// as (sorted global indices, values) (MUMPS: the sparse right-hand
    /// side prunes the forward elimination; collective).
    void
    solve_sparse(dealii::TrilinosWrappers::MPI::Vector &x,
                 const std::vector<unsigned int>       &indices,
                 const std::vector<double>             &values) const;

    /// The entries (A^-1)(rows[i], columns[j]), on every process, as
    /// G[j * rows.size() + i] (column by column); @p rows and @p columns
    /// sorted global indices. MUMPS only (ICNTL(30): only the parts of the
    /// factors on the paths between those rows and columns are traversed;
    /// measured on the 29 645-DoF pore mesh: 0.7 ms for one column and 26 ms
    /// for 397 columns of 397 rows, against 10-15 ms for one full solve).
    /// Collective.
    std::vector<double>
    inverse_entries(const std::vector<unsigned int> &rows,
                    const std::vector<unsigned int> &columns) const;

    /// Whether initialize() has been called (and release() not since).
    bool
    initialized() const;

    /// Free the factors.
    void
    release();

  private:
    struct Implementation;
    std::unique_ptr<Implementation> impl;
  };
} // namespace permeate
