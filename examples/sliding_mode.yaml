# Runs the controller of examples/sliding_mode.py (registered as `SlidingMode` in
# config/config.yaml) in a scenario and a study of its own, merged into the config:
#
#   .venv/bin/snakemake --cores 2 --configfile examples/sliding_mode.yaml   # + its Table 2, figures
#   .venv/bin/snakemake --cores 2 study_sliding_mode_payload_summary \
#       --configfile examples/sliding_mode.yaml
#
# (`--configfile` takes every word after it, so targets come first.)
#
# A separate file, so that the default pipeline (`all`, the stored baselines, CI) runs
# exactly what it ran before (docs/controllers.md).
scenarios:
  sliding_mode:                    # the paper's experiment (Section 4.2), beside the paper's
    trajectory: {type: circle, radius: 0.1, frequency: 1.0, center: [0.0, 0.0, 0.5]}
    payload: {mass: 40.0, time: 3.0, inertia: [0.1333, 0.1333, 0.2]}
    duration: 10.0
    sample_period: 0.001
    initial_condition: desired
    sensor_noise: null
    controllers: [SMRAC, DASCS, SlidingMode]
    compare_with_paper: true       # its Table 2 beside the paper's; SlidingMode has no paper column
studies:
  sliding_mode_payload:
    description: "the sliding-mode example against DASCS, payload mass"
    base: sliding_mode
    controllers: [DASCS, SlidingMode]
    values:
      payload.mass: [0.0, 20.0, 40.0, 60.0]
