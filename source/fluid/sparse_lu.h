// A sparse LU factorisation of a small matrix held by one process
// (UMFPACK, Davis 2004, ACM TOMS 30:196), for the local update's patch
// systems (source/fluid/local_update_solver.cc). Unlike deal.II's
// SparseDirectUMFPACK it keeps the symbolic analysis while the pattern is
// unchanged, and solves without UMFPACK's iterative refinement (the patch
// solve is a preconditioner inside FGMRES: the refinement's two extra
// products and solves per call bought nothing; measured 3.8e3-DoF patch:
// 11 ms a solve with refinement).
#pragma once

#include <mpi.h>

#include <vector>

namespace permeate
{
  namespace fluid_internal
  {
    class SparseLU
    {
    public:
      SparseLU() = default;
      ~SparseLU();
      SparseLU(const SparseLU &) = delete;
      SparseLU &
      operator=(const SparseLU &)
        = delete;

      /// Factorise the n x n matrix given by rows: row r has the entries
      /// (col[e], value[e]) for e in [start[r], start[r+1]), columns sorted
      /// within each row.
      void
      factorize(const std::vector<long>   &start,
                const std::vector<long>   &col,
                const std::vector<double> &value);

      /// x <- A^-1 x.
      void
      solve(double *x) const;

      void
      clear();

    private:
      std::vector<long>   ap, ai; // the pattern, as UMFPACK's columns of A^T
      std::vector<double> ax;
      void               *symbolic = nullptr, *numeric = nullptr;
      mutable std::vector<double> rhs, work;
      mutable std::vector<long>   iwork;
    };

    /// The same for a matrix made of independent blocks (the patches of
    /// particles far apart): the connected components of its pattern are
    /// found and factorised one by one, so that the cost grows with the
    /// number of particles, not with the square of it (one UMFPACK
    /// factorisation of all patches together was measured at 27 ms per
    /// particle for 32 particles on the D = 5 um pore).
    ///
    /// On several processes (the matrix replicated on each) the blocks are
    /// shared out: each block is factorised and solved by one process only,
    /// chosen by a greedy balance of the blocks' entries that every process
    /// computes alike, and solve() sums the parts over the processes. Each
    /// entry of the solution then comes from exactly one process (the others
    /// add zeros), so it is bit for bit the one-process result. It divides
    /// the work only as far as the blocks allow: in the fig12 scene at phi =
    /// 0.15 (15 particles, 2026-12-24) the particles in and at the pore form
    /// one block that took 40 of the 41 s of factorisation at two ranks.
    class BlockSparseLU
    {
    public:
      /// As SparseLU::factorize(); the pattern must be structurally
      /// symmetric. Collective over @p comm when it has several processes
      /// (the same matrix on each).
      void
      factorize(const std::vector<long>   &start,
                const std::vector<long>   &col,
                const std::vector<double> &value,
                MPI_Comm                   comm = MPI_COMM_SELF);
      /// x <- A^-1 x (collective as factorize()).
      void
      solve(double *x) const;
      void
      clear();
      /// Number of blocks and size of the largest.
      unsigned int
      n_blocks() const
      {
        return members.size();
      }

    private:
      /// Which blocks this process factorises (mine).
      void
      assign_blocks(const std::vector<long> &start);

      std::vector<std::vector<long>> members; ///< global rows of each block
      std::vector<SparseLU>          blocks;
      std::vector<bool>              mine; ///< factorised by this process
      long                           size         = 0;
      MPI_Comm                       communicator = MPI_COMM_SELF;
      int                            n_processes  = 1; ///< of communicator
      mutable std::vector<double>    local;
    };
  } // namespace fluid_internal
} // namespace permeate
