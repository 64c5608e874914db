"""POLYHEDRON post-processing: ETC, relaxation, slice profiles, contact statistics and the per-shape
summary table from LAMMPS outputs (fix ave/time files, logs, dump local). See python/post/README.md."""
__version__ = "0.1.0"
