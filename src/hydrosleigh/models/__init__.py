"""Physical models built on the kernels and the EPS engine: thin objects that validate their input once.

Round 2 adds the planar sleigh with circulation, its friction and vakonomic realisations, the driven
sleigh, and the sleigh among point vortices, each in a module of its own.
"""

__all__ = []
