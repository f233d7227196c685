"""Operability campaigns: where the two-stage cable robot can work, over sea states.

`cableops run CAMPAIGN.toml --out DIR` runs the native `cablesim` once per case (sea state x
seed x robot parameters) on a Dask cluster and writes cases.csv, limits.csv, operability.json
and plots into DIR. See docs/operability.md.
"""

__version__ = "0.1.0"
