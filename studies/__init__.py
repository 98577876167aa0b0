"""Trade studies of the TBCC engine on Dask: mission sweeps with parameter overrides, the
paper's transition-Mach study and installed engine decks, run by `python -m studies`.

Each task is one run of the project's own binaries (`target/release/fmu --mission-only
--set ...` for a mission of the packed SSP, `target/release/tbcc-turbofan combined` for a
deck point); results gather into one CSV table, one row per run. See docs/studies.md.
"""
