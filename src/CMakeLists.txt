# One folder a layer and a library (docs/architecture.md). A layer links only layers before it
# in the order base, model, plant, control, sim, scenario, sweep, tune, study, graphics, compare,
# report, cli (graphics needs base alone; scenario's runController drives sim/).
#
# spacearm_layer(target): the target's headers are included as "<folder>/Header.h" through an
# include root of its own that holds only its folder, and the roots reach a target only through
# what it links: a layer cannot include the headers of a layer it does not link, nor of a higher
# one (tests/layout/check-layers.sh checks the includes against the order above as well).
function(spacearm_layer target)
  file(RELATIVE_PATH folder ${SPACEARM_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  set(root ${CMAKE_BINARY_DIR}/layers/${folder})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${folder} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${root})
endfunction()

add_subdirectory(base)      # files read within bounds and written whole, quoting, hashing,
                            # provenance, the job graph, the embedded resources (no domain)
add_subdirectory(model)     # Table 4 parameters, Eq. (11), the DEM's M', C', M*, C* (Eigen)
add_subdirectory(plant)     # Simbody builders of the free-floating system and the DEM
add_subdirectory(control)   # fuzzy gain scheduler, sliding-mode-PID law, baselines
add_subdirectory(sim)       # a run: plant + controller + integrator, the trace, the metrics
add_subdirectory(scenario)  # TOML scenario files, URDF arms, located errors, embedded cases
add_subdirectory(sweep)     # robustness sweeps: drawn plants, the runs' rows, their SQLite file
if(SPACEARM_FUZZ)  # the fuzz build: the layers to sweep/, and what compare reads
  add_subdirectory(graphics)  # PNG bytes only
  add_subdirectory(compare)   # its readers only
  return()
endif()
add_subdirectory(tune)      # the gain tuner: NLopt's global search and local polish
add_subdirectory(study)     # the robustness study, the gain comparison, the claims' evidence
add_subdirectory(graphics)  # raster/, plot/ (Cairo figures), render/ (OSMesa frames)
add_subdirectory(compare)   # two reports side by side
add_subdirectory(report)    # the report's assembly: figures, frames, sections, pages
add_subdirectory(cli)       # the spacearm executable
