# Dependency order. Plugins may link force_api, astro-free math libraries (radiation, earth,
# steering, geopotential) and astro (third-body: the ERFA Moon) but never host; the check in the
# top-level CMakeLists.txt (sailforce_check_layers) enforces that.
add_subdirectory(io)         # sailforce::io          STATIC  hostile-input-safe files, names, processes (POSIX)
add_subdirectory(api)        # sailforce::force_api   SHARED  the plugin API (plugins link only this)
add_subdirectory(astro)      # sailforce::astro       STATIC  time scales, frames, elements, Sun, integrators' helpers
add_subdirectory(radiation)  # sailforce::radiation   STATIC  optics, flat-plate response, view factors, shadow
add_subdirectory(earth)      # sailforce::earth       STATIC  Earth flux: Knocke zonal model, gridded maps, zonal fits
add_subdirectory(steering)   # sailforce::steering    STATIC  locally optimal cone angles
add_subdirectory(geopotential)  # sailforce::geopotential STATIC  spherical-harmonic gravity fields, normalised Legendre functions
add_subdirectory(host)       # sailforce::sailforce   registry, loader, scenario, propagator (apps and tests)
