# One folder a layer. A layer links only layers before it in the order base, model, plant, control,
# sim, scenario (its runController drives sim/), sweep, report, cli; tune/ links none of them
# (the command gives it its runs). scenario/ is added before sim/
# below; that is harmless, as CMake resolves target links only after reading every folder.
add_subdirectory(base)      # bounded input files, shell/terminal/CSV quoting (no domain)
add_subdirectory(model)     # Table 4 parameters, Eq. (11), the DEM's M', C', M*, C* (Eigen)
add_subdirectory(plant)     # Simbody builders of the free-floating system and the DEM
add_subdirectory(control)   # fuzzy gain scheduler, sliding-mode-PID law, baselines
add_subdirectory(scenario)  # TOML scenario files, located errors, embedded cases
add_subdirectory(sim)       # a run: plant + controller + integrator, the trace, the metrics
if(SPACEARM_FUZZ)  # the fuzz build: the layers down to scenario/, and what compare and merge read
  add_subdirectory(sweep)           # the SQLite reader of merge
  add_subdirectory(report/raster)   # PNG bytes only (spacearm_png)
  add_subdirectory(report/compare)  # its readers only (spacearm_compare_readers)
  return()
endif()
add_subdirectory(sweep)     # robustness sweeps: drawn plants, the runs' rows, their SQLite file
add_subdirectory(tune)      # the gain tuner: NLopt's global search and local polish
add_subdirectory(report)    # plot/ (Cairo figures), render/ (OSMesa frames), pages
add_subdirectory(cli)       # the spacearm executable
