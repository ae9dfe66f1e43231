// Wall-clock time for the DEM's TimingStatistics, shared by the source
// files of ParticleSystem (an internal header of source/dem).
#pragma once

#include <chrono>

namespace permeate
{
  namespace dem
  {
    namespace internal
    {
      inline double
      seconds_now()
      {
        return std::chrono::duration<double>(
                 std::chrono::steady_clock::now().time_since_epoch())
          .count();
      }
    } // namespace internal
  }   // namespace dem
} // namespace permeate
