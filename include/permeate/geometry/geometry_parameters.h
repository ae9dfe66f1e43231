// The entries of the subsections `Geometry' and `Mesh' (SI units): the
// fluid region and how its mesh is built and refined. Their table
// (core/parameter_table.h) is in source/geometry/geometry_parameters.cc; checks
// that involve other concerns (a pore narrower than a particle, ...) are the
// scene's (simulator/parameters.h).
#pragma once

#include <permeate/core/enum_names.h>
#include <permeate/core/parameter_table.h>

#include <array>
#include <string>
#include <vector>

namespace permeate
{
  enum class GeometryType
  {
    membrane_pore,
    channel,
    cylinder_in_channel
  };

  enum class LateralBoundary
  {
    slip,
    no_slip,
    periodic
  };

  /// `Geometry/Cross section' (3D channels).
  enum class CrossSection
  {
    rectangle,
    round
  };

  /// `Geometry/Cross section'.
  inline const EnumNames<CrossSection> &
  enum_names(CrossSection)
  {
    static const EnumNames<CrossSection> names{{CrossSection::rectangle,
                                                "rectangle"},
                                               {CrossSection::round, "round"}};
    return names;
  }

  /// `Geometry/Type'.
  inline const EnumNames<GeometryType> &
  enum_names(GeometryType)
  {
    static const EnumNames<GeometryType> names{
      {GeometryType::membrane_pore, "membrane pore"},
      {GeometryType::channel, "channel"},
      {GeometryType::cylinder_in_channel, "cylinder in channel"}};
    return names;
  }

  /// `Geometry/Lateral boundary'.
  inline const EnumNames<LateralBoundary> &
  enum_names(LateralBoundary)
  {
    static const EnumNames<LateralBoundary> names{
      {LateralBoundary::slip, "slip"},
      {LateralBoundary::no_slip, "no-slip"},
      {LateralBoundary::periodic, "periodic"}};
    return names;
  }

  /// Largest `Geometry/Membrane/Number of pores' (the DEM keeps one
  /// tangential spring per wall body and particle, dem/particle.h).
  constexpr unsigned int max_pores = 8;

  /// A lateral interval [lower, upper] (a pore between its walls, or a
  /// solid block of the membrane between two pores); the unit is the
  /// caller's (m in the parameters, non-dimensional in Domain).
  struct PoreSpan
  {
    double lower;
    double upper;

    double
    width() const
    {
      return upper - lower;
    }

    double
    centre() const
    {
      return (lower + upper) / 2;
    }
  };

  struct GeometryParameters
  {
    /// `Dimension' (declared by the scene, simulator/parameters.cc).
    unsigned int dimension = 2;

    // Geometry
    GeometryType geometry_type      = GeometryType::membrane_pore;
    double       length             = 21e-6;
    double       height             = 6e-6;
    double       membrane_position  = 10.5e-6;
    double       membrane_thickness = 10e-6;
    /// `Number of pores', `Pore width' (one value, or one per pore),
    /// `Pore centre' (of the first pore), `Pore pitch'.
    unsigned int        n_pores = 1;
    std::vector<double> pore_widths{2e-6};
    double              pore_centre      = 3e-6;
    double              pore_pitch       = 0;
    LateralBoundary     lateral_boundary = LateralBoundary::slip;
    /// 3D: the channel's cross section, its extent W along z (0: the
    /// height) and the condition on the sides z = 0 and z = W.
    CrossSection    cross_section    = CrossSection::rectangle;
    double          depth            = 0;
    LateralBoundary depth_boundary   = LateralBoundary::slip;
    double          reference_length = 0; // 0: chosen by the geometry

    // Mesh
    double       coarse_cell_size         = 0; // 0: automatic
    unsigned int global_refinements       = 2;
    unsigned int corner_refinements       = 3;
    double       corner_refinement_radius = 1e-6;
    /// Ties at the corner-refinement radius counted as outside.
    bool         symmetric_corner_refinement = false;
    unsigned int pore_refinements            = 1;
    double       pore_refinement_margin      = 1e-6;
    unsigned int obstacle_refinements        = 0;
    unsigned int particle_refinements        = 0;
    double       particle_refinement_margin  = 1e-6;
    /// false: the particle refinements are a static region around the
    /// initial particles; true: a band that follows every particle.
    bool         particle_band             = false;
    double       particle_band_update      = 0.5; ///< fraction of the margin
    unsigned int adaptive_cycles           = 0;
    double       adaptive_refine_fraction  = 0.3;
    double       adaptive_coarsen_fraction = 0;
    unsigned int adaptive_max_cells        = 400000;

    /// The entries of `Geometry' and `Mesh' (core/parameter_table.h).
    static const ParameterTable<GeometryParameters> &
    parameter_table();

    /// 3D: the extent W of a rectangular cross section along z [m].
    double
    channel_depth() const
    {
      return depth > 0 ? depth : height;
    }

    /// Whether the scene has a membrane with a pore.
    bool
    has_membrane() const
    {
      return geometry_type == GeometryType::membrane_pore;
    }

    /// The membrane's streamwise extent [m]: {x0, x1} = Position -+
    /// Thickness / 2, the pore inlet and outlet planes (membrane pore
    /// scenes).
    PoreSpan
    membrane_span() const
    {
      return {membrane_position - membrane_thickness / 2,
              membrane_position + membrane_thickness / 2};
    }

    /// The pores, lowest first [m] (membrane pore scenes; empty otherwise):
    /// pore k is centred at Pore centre + k Pore pitch. The one place the
    /// entries become walls: the mesh (geometry/domain.h), the DEM walls,
    /// the checks and the diagnostics all take the pores from here.
    std::vector<PoreSpan>
    pores() const;

    /// The solid blocks of the membrane between and around the pores [m],
    /// lowest first: N + 1 lateral intervals, the first from -inf, the last
    /// to +inf; with the membrane's x-range they are its solid region.
    std::vector<PoreSpan>
    membrane_blocks() const;

    /// Refuses (input::fail, naming the entry) pores that are not > 0 wide,
    /// do not fit inside (0, H), overlap their neighbours, or have a
    /// number of widths other than 1 or `Number of pores'.
    void
    check_pores() const;

    /// Distance [m] from the point (x, y) [m] to the membrane's solid (0
    /// inside it, +inf without membrane); periodic images are not seen.
    double
    distance_to_membrane(double x, double y) const;

    /// The width of the narrowest pore [m] (+inf without membrane).
    double
    narrowest_pore_width() const;

    /// The reference length the geometry chooses when `Geometry/Reference
    /// length' is 0 [m]: the paper's particle diameter (1 um) for the pore,
    /// the height for the channel, 1 m for the DFG cylinder.
    double
    default_reference_length() const;
  };

  /// The cell sizes of a body-fitted particle mesh made by gmsh
  /// (geometry/particle_mesh.h); entries of `Body-fitted particle'
  /// (reference/body_fitted_parameters.h).
  struct ParticleMeshSizes
  {
    /// Cells per diameter on the particle surface (size d / N), the cell
    /// size in and near the pore, the far-field size [m] (0: automatic),
    /// and the growth rate of the size away from the particle.
    unsigned int surface_cells  = 16;
    double       pore_cell_size = 0;
    double       far_cell_size  = 0;
    double       size_growth    = 0.3;
    /// The particle surface must keep this distance [m] from every wall.
    double minimum_gap = 1e-8;
  };

  /// What the mesh must know of the particles of a scene (SI).
  struct MeshParticles
  {
    /// Particle diameter [m].
    double diameter = 0;
    /// Centres [m] of the initial particles: a static fine region of
    /// `Mesh/Particle refinements' around each (not with the moving band,
    /// which coupling/refinement_band.h makes and keeps).
    std::vector<std::array<double, 2>> initial;
    /// A body-fitted particle mesh from gmsh instead of the structured one:
    /// the disk of this centre [m] cut out when there is one (none: the
    /// particle-free reference on a mesh of the same sizes).
    bool                               body_fitted_mesh = false;
    std::vector<std::array<double, 2>> cut_out;
    ParticleMeshSizes                  mesh_sizes;
    /// Where gmsh's input and output go.
    std::string mesh_directory;
  };

  /// The name used in the parameter file.
  inline std::string
  to_string(const GeometryType g)
  {
    return name_of(g);
  }
} // namespace permeate
