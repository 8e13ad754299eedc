"""Memory of a scene, estimated from the deck before anything is allocated.

Particle counts come from each body's region volume over the volume per lattice point, bytes per
particle from the scene's field list plus the pair list (the numbers `--dry-run` prints).  A run
whose estimate exceeds the memory available to each rank is refused with those numbers, instead
of dying in numpy with an ArrayMemoryError, or swapping, half-way through building the lattice.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import math
import socket
from pathlib import Path

import numpy as np

from .errors import DeckError
from .neighbours.cell_list import PAIR_INDEX
from .particles import Particles
from .scene.regions import registry as regions

# Neighbours inside the support of a lattice particle, per unit eta^d (cubic spline, support 2h):
# the pair list stores half of them.
_SUPPORT_VOLUME = {1: 2.0, 2: math.pi, 3: 4.0 / 3.0 * math.pi}
GiB = 2.0 ** 30
# Blocks of at least this size are mapped by themselves (glibc's M_MMAP_THRESHOLD, below): its
# default starting value, kept fixed (1 MiB measured 10-20 B per particle more: the scalar
# columns of 1e5 rows, 0.8 MB, then stayed in the heap).
LARGE_BLOCK = 2 ** 17
_M_MMAP_THRESHOLD = -3   # glibc malloc.h


def return_large_blocks() -> bool:
    """Have the C allocator give every block of LARGE_BLOCK bytes or more back to the system
    when it is freed (glibc only; True if set).

    A step allocates and frees scratch arrays of a few to a few tens of bytes per row (the
    force pass's stress tensors, the pair search's sorted copies, the mirror transforms).  By
    default glibc raises its mmap threshold to the size of each large block freed, up to 32
    MiB, so from the first step on these arrays come from the heap, whose freed pages stay
    resident between the allocations of different sizes: measured on the 3D Taylor rod between
    1e5 and 3e5 particles, some 150 B per particle more peak RSS than with the threshold fixed
    (issue 17, docs/performance.md).  A fixed threshold also leaves the unused capacity of the particle
    and pair buffers (np.zeros, np.empty) unmapped until it is written.  Cost: the kernel
    zero-fills the pages of each fresh scratch array, within the noise of a step."""
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name) if name else None
        mallopt = getattr(libc, "mallopt", None)
    except OSError:
        return False
    return bool(mallopt is not None and mallopt(_M_MMAP_THRESHOLD, LARGE_BLOCK) == 1)


def bytes_per_particle(plan) -> tuple[int, float]:
    """(bytes of the particle fields, bytes of the pair list) per particle of the plan's scene
    (plan.py: its fields, kernel support and smoothing eta)."""
    ndim = plan.ndim
    fields = Particles(ndim, plan.fields, 0).nbytes_per_particle()
    support = plan.kernel.support
    neighbours = _SUPPORT_VOLUME[ndim] * (support / 2.0 * 2.0 * plan.smoothing.eta) ** ndim
    # half the neighbours are stored (each pair once), as two row indices of PAIR_INDEX
    return fields, neighbours / 2.0 * 2 * np.dtype(PAIR_INDEX).itemsize


def particle_estimates(deck) -> list[float]:
    """Approximate particle count of each body (a float: it may be astronomically large)."""
    ndim, geometry = deck.domain.ndim, deck.domain.geometry
    counts = []
    for body in deck.bodies:
        spacing = body.lattice.spacing
        if geometry == "spherical":
            lower, upper = regions.radial_extent(body.region)
            counts.append((upper - lower) / spacing)
            continue
        per_point = spacing ** ndim
        if body.lattice.type == "hexagonal":
            per_point *= math.sqrt(3.0) / 2.0 if ndim == 2 else 1.0 / math.sqrt(2.0)
        counts.append(regions.measure(body.region, ndim, geometry) / per_point
                      if per_point > 0 else math.inf)
    return counts


def available_bytes() -> float | None:
    """Memory this node can still give (MemAvailable, capped by a cgroup limit), or None."""
    found = []
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                found.append(float(line.split()[1]) * 1024.0)
    except OSError:
        pass
    try:
        limit = Path("/sys/fs/cgroup/memory.max").read_text().strip()
        used = Path("/sys/fs/cgroup/memory.current").read_text().strip()
        if limit != "max":
            found.append(float(limit) - float(used))
    except (OSError, ValueError):
        pass
    return min(found) if found else None


def shortfall(per_rank: float, comm) -> float | None:
    """None when `per_rank` bytes (this rank's need) fit in what each rank of this node has
    available on every rank; else the smallest memory available per rank, for the message.
    Collective (the ranks compare host names, to share a node's memory among its ranks)."""
    hosts = comm.allgather(socket.gethostname())
    sharing = hosts.count(hosts[comm.rank])
    free = available_bytes()
    fits = free is None or per_rank <= free / sharing
    if not comm.any(not fits):
        return None
    return comm.min(math.inf if free is None else free / sharing)


def restart_refusal(plan, comm, counts, same_layout: bool) -> str | None:
    """The same check for a restart, before the checkpoint's rows are read: `counts` are the
    particles of the checkpoint's slabs, read back as they were on the rank count that wrote them
    (`same_layout`), else in balanced blocks.  None when they fit, else the reason (collective)."""
    fields, pairs = bytes_per_particle(plan)
    per_particle = fields + pairs
    total = int(sum(counts))
    if same_layout:
        rows = [int(c) for c in counts]
    else:
        rows = [total * (r + 1) // comm.size - total * r // comm.size for r in range(comm.size)]
    free = shortfall(rows[comm.rank] * per_particle, comm)
    if free is None:
        return None
    return (f"it holds {total} particles, ~{total * per_particle / GiB:.3g} GiB at "
            f"{per_particle:.0f} bytes/particle, up to {max(rows) * per_particle / GiB:.3g} GiB "
            f"per rank on {comm.size} rank(s), but only {free / GiB:.3g} GiB are available per "
            "rank: restart on more nodes (a checkpoint can be read on any rank count)")


def check_fits(deck, comm, plan) -> None:
    """Refuse, before allocating, a scene (the deck's bodies, the plan's fields) whose estimate
    per rank exceeds what each rank of this node has available.  Collective (the ranks compare
    host names)."""
    counts = particle_estimates(deck)
    fields, pairs = bytes_per_particle(plan)
    total = sum(counts)
    per_rank = total * (fields + pairs) / comm.size
    free = shortfall(per_rank, comm)
    if free is None:
        return
    k = max(range(len(counts)), key=lambda i: counts[i])
    body = deck.bodies[k]
    raise DeckError(f"bodies[{k}].lattice.spacing", f"{body.lattice.spacing:g} cm",
                    f"the scene would have ~{total:.3g} particles (body '{body.name}' "
                    f"~{counts[k]:.3g}), ~{total * (fields + pairs) / GiB:.3g} GiB at "
                    f"{fields + pairs:.0f} bytes/particle, {per_rank / GiB:.3g} GiB per rank on "
                    f"{comm.size} rank(s), but only {free / GiB:.3g} GiB are available per rank: use a "
                    "coarser spacing, or more nodes")
