// Convenience header: the whole DEM core (no deal.II dependency).
#pragma once

#include <permeate/dem/force_model.h>
#include <permeate/dem/force_models.h>
#include <permeate/dem/neighbour_search.h>
#include <permeate/dem/parameter_entries.h>
#include <permeate/dem/parameters.h>
#include <permeate/dem/particle.h>
#include <permeate/dem/particle_system.h>
#include <permeate/dem/types.h>
#include <permeate/dem/wall_geometry.h>
