#ifndef IMMIX_H
#define IMMIX_H
/*
   libimmix: kinetic theory of granular mixtures (inelastic Maxwell particles exactly,
   inelastic hard spheres in the Sonine approximation) and its DSMC check.

   One header for a host program:  #include <immix.h>,  build with
     cc prog.c $(pkg-config --cflags --libs immix)

   Layers (data flow one way):
     mixture (species, masses, fractions, restitution)      immix/mixture.h
       and, dense (Enskog), its pair correlation at contact    immix/rdf.h
     -> collisional moments (the exact Maxwell engine)      immix/moments.h
     -> homogeneous cooling state                           immix/hcs_solver.h (any s, any
        collision model), immix/hcs.h, immix/multi.h, immix/hierarchy.h
     -> Navier-Stokes coefficients                          immix/transport.h
     -> spectrum and spatial modes                          immix/spectrum.h, immix/spatial.h
     the DSMC beside them as the independent check           immix/dsmc.h, immix/dsmc_multi.h,
        immix/dsmc_checkpoint.h, immix/dsmc_spatial.h, immix/dsmc_spatial_dm.h; uniform shear flow immix/usf.h
     theory-vs-DSMC predictions, above both                   immix/compare.h
     a flat interface for other languages (Python)          immix/flat.h
*/
#define IMMIX_VERSION_MAJOR 0
#define IMMIX_VERSION_MINOR 2
#define IMMIX_VERSION_PATCH 0

#include <immix/sys.h>
#include <immix/context.h>
#include <immix/options.h>
#include <immix/mixture.h>
#include <immix/rdf.h>
#include <immix/dense.h>
#include <immix/moments.h>
#include <immix/hcs.h>
#include <immix/hierarchy.h>
#include <immix/transport.h>
#include <immix/multi.h>
#include <immix/hard_spheres.h>
#include <immix/enskog.h>
#include <immix/collision.h>
#include <immix/hcs_solver.h>
#include <immix/spectrum.h>
#include <immix/spatial.h>
#include <immix/dsmc.h>
#include <immix/dsmc_checkpoint.h>
#include <immix/dsmc_estimators.h>
#include <immix/dsmc_ensemble.h>
#include <immix/dsmc_multi.h>
#include <immix/dsmc_spatial.h>
#include <immix/dsmc_spatial_dm.h>
#include <immix/usf.h>
#include <immix/compare.h>
#include <immix/compare_dsmc.h>
#include <immix/flat.h>

#endif
