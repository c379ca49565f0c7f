import nbformat as nbf
md = nbf.v4.new_markdown_cell; code = nbf.v4.new_code_cell
cells = [
md("""# Rotation schemes

This chapter sets out the five dual-axis rotation schemes that the paper compares, what is
known about each, how a letter string becomes a physical turntable motion, and which of the
paper's statements about the schemes (claims 1-3) the computed properties confirm.

**Provenance first.** Only Option 1, the traditional 16-position scheme, could be recovered
from public sources. Options 2 and 4 are *reconstructions* built from the properties the paper
states; Options 3 and 5 are the outcome of the scheme search (or, while the status column
says `provisional`, placeholders that meet the stated properties by construction). None of
Options 2-5 is the paper's own table; every table and figure below carries the status."""),
code("""import math
import numpy as np
import pandas as pd
import matplotlib.pyplot as plt
import rinslib
from rinslib import catalogue, get_scheme, Scheme
from rinslib.properties import odd_symmetries, scheme_properties
from rinslib.reporting import (catalogue_table, readings_table, scheme_claims_table,
                               sequence_table, odd_symmetry_definitions_table)
from rinslib.plotting import scheme_label, scheme_color, use_book_style

use_book_style()
pd.set_option("display.max_colwidth", 120)
schemes = list(catalogue().values())"""),
md("""## The catalogue and its provenance

Each scheme is data (`data/schemes/option*.csv`): an ordered list of moves with a name,
aliases, a status and its source. The letters follow the paper: A = Z+180, B = Z−180,
C = Y+180, D = Y−180, E = Z+90, F = Z−90, G = Y+90, H = Y−90."""),
code("""catalogue_table()"""),
md("""## Frames and readings

The IMU frame p sits on the inner gimbal of a dual-axis turntable whose outer axis z is fixed
to the base: $C_p^b = R_z(\\alpha)\\,R_y(\\beta)$, with p = b at the start. A letter string
is not a motion until it says about which axes its angles are measured. The library supports
three readings and converts between them without changing the motion:

* `base` — rotations about the base-fixed axes ($C \\leftarrow R\\,C$); a y move is only
  possible at $\\alpha$ = 0 or 180°. **Project default for the paper's letter strings.**
* `imu` — rotations about the IMU's current axes ($C \\leftarrow C\\,R$), as the PSINS toolbox
  applies its schedules; a z move is only possible at $\\beta$ = 0 or 180°.
* `gimbal` — increments of the gimbal angles; always realisable.

The paper does not state its reading. The table below (recomputed by the library) gives the
maximum scale-factor attitude residual per axis, in units of π, for a unit scale-factor
error on all gyros (Earth rate ignored), for the Option 1 letters and the Option 2 candidate
letters under each reading. Only the `base` reading makes the paper's argument hold: the
string with the 720° cumulative angle (Option 1) leaves the larger residuals (0, 4, 4)
while the 180° string leaves (0, 1, 1). Read as `imu`, the ranking is reversed. Note also
that Option 1 read as `base` is the same physical motion as the Option 2 letters read as
`imu`, and vice versa."""),
code("""readings_table()"""),
code("""o1_base = get_scheme("option1")
o2_letters_imu = Scheme.from_sequence("A C B D D B C A B D A C C A D B", reading="imu")
same = np.allclose(o1_base.gimbal_path().delta, o2_letters_imu.gimbal_path().delta)
print("Option 1 letters read as base == Option 2 letters read as imu (same gimbal motion):", same)
print("Option 1 rewritten in the imu reading:", o1_base.in_reading("imu").letters)"""),
md("""## Sequence tables (the layout of the paper's Tables 1 and 2)

For every option: position, letter, axis, direction and angle of the move, the running sums
of the listed angles (the paper's "cumulative rotation angle"), and the orientation reached:
the physical gimbal angles and which IMU axes point up and north. Table 1 of the paper is
Option 1; Table 2 is the paper's 64-position sequence, which is **not public** — the Option 5
table here is the project's reconstruction, labelled with its status."""),
]
for i in range(1, 6):
    cells.append(code(f"""s = get_scheme("option{i}")
print(scheme_label(s), "-", s.positions, "positions, reading", s.reading)
sequence_table(s)"""))
cells += [
md("""## Cumulative rotation angle (the paper's Figures 2-5)

Left: running sums of the listed z and y angles, as the paper plots them (Figure 2 for the
traditional scheme's 720°, Figures 3 and 4 for the 180° schemes of refs [24] and [30],
Figure 5 for the 64-position scheme). Right: the physical gimbal angles $\\alpha$ and
$\\beta$ reached at each position, which differ from the listed sums in the `base` reading
(a y move at $\\alpha$ = 180° turns the inner gimbal the other way)."""),
code("""from matplotlib.ticker import MultipleLocator
fig, axes = plt.subplots(len(schemes), 2, figsize=(11, 2.3 * len(schemes)))
for row, s in zip(axes, schemes):
    k = np.arange(s.positions + 1)
    cum = np.degrees(s.listed_cumulative())
    p = s.gimbal_path()
    row[0].step(k, cum[:, 0], where="post", label="z (listed sum)")
    row[0].step(k, cum[:, 1], where="post", label="y (listed sum)", ls="--")
    row[1].step(k, np.degrees(p.alpha), where="post", label="alpha (outer gimbal)")
    row[1].step(k, np.degrees(p.beta), where="post", label="beta (inner gimbal)", ls="--")
    row[0].set_title(scheme_label(s), fontsize=9, loc="left")
    for ax in row:
        lo, hi = ax.get_ylim()
        ax.yaxis.set_major_locator(MultipleLocator(180 if hi - lo <= 1000 else 720))
        ax.set_xlim(0, s.positions)
    row[0].set_ylabel("deg")
axes[0, 0].legend(loc="upper left", fontsize=8); axes[0, 1].legend(loc="upper left", fontsize=8)
axes[-1, 0].set_xlabel("position"); axes[-1, 1].set_xlabel("position")
fig.suptitle("Cumulative rotation angle per option (cf. paper Figures 2-5)", y=1.0)
fig.tight_layout()
plt.show()"""),
md("""*Figure 1.1 — Cumulative rotation angle of Options 1-5 (left, the paper's measure,
cf. its Figures 2-5) and the physical gimbal angles (right). Option 1 (recovered) reaches
720° on both axes; the reconstructed Options 2 and 4 and Options 3 and 5 stay within 180°.*

The right-hand column shows something the paper's measure hides: in the `base` reading a
y move made at $\\alpha$ = 180° turns the inner gimbal the other way, so the physical inner
angle $\\beta$ can travel much further than the listed sums suggest (by several turns for
some schemes). The listed sum is the paper's measure and is what claim 1 is judged on; the
physical travel matters for cable wrap and for slip-ring-free turntables, and it is
reported as `max_gimbal_deg` by `python -m rinslib schemes --json`."""),
md("""## Odd symmetry (the paper's Figure 5)

The paper counts "odd-symmetric relations" between the z and y angle profiles (12 for its
64-position scheme, 8 for ref [24], 4 for ref [30]) but gives no formal definition. The
project's definition (`rinslib.properties.odd_symmetries`) reads its example "z positions
10-18 are odd-symmetric to y positions 18-26" as a point reflection: the profile of one axis
leaving position $c$ is the reflection, through the point at $c$, of the profile of an axis
arriving at $c$, over $h$ moves:

$$\\theta_{out}(c+j)-\\theta_{out}(c) = -\\bigl(\\theta_{in}(c-j)-\\theta_{in}(c)\\bigr),\\quad j=1..h,$$

for the axis pairs (z, y), (y, z) across axes and (z, z), (y, y) on each axis, with
$h = N/8$ (the paper's ratio: $h = 8$ for 64 positions), not wrapping the cycle and
ignoring pairs of flat segments. Other readings of the prose are possible; the counts below
are what this definition gives, and claim 3 is judged on them."""),
code("""s5 = get_scheme("option5")
rel = odd_symmetries(s5)
print(f"{scheme_label(s5)}: {len(rel)} relations with half-width {rel[0].half_width if rel else s5.positions // 8}")
for r in rel[:12]:
    (a0, a1), (b0, b1) = r.windows()
    print(f"  {r.axis_in} positions {a0}-{a1}  ->  {r.axis_out} positions {b0}-{b1}")
if len(rel) > 12:
    print(f"  ... and {len(rel) - 12} more")"""),
code("""cum = np.degrees(s5.listed_cumulative())
k = np.arange(s5.positions + 1)
fig, ax = plt.subplots(figsize=(11, 3.2))
ax.step(k, cum[:, 0], where="post", label="z (listed sum)")
ax.step(k, cum[:, 1], where="post", ls="--", label="y (listed sum)")
cross = [r for r in rel if r.axis_in != r.axis_out]
if cross:
    r = cross[0]
    (a0, a1), (b0, b1) = r.windows()
    ax.axvspan(a0, a1, color="C0", alpha=0.12, label=f"{r.axis_in} {a0}-{a1}")
    ax.axvspan(b0, b1, color="C1", alpha=0.12, label=f"{r.axis_out} {b0}-{b1}")
ax.set_xlabel("position"); ax.set_ylabel("deg"); ax.set_xlim(0, s5.positions)
ax.legend(ncol=4, fontsize=8, loc="lower left")
ax.set_title(f"Odd-symmetric segments, {scheme_label(s5)} (cf. paper Figure 5)", fontsize=10)
plt.show()"""),
md("""*Figure 1.2 — The cumulative-angle profile of Option 5 with the first cross-axis
odd-symmetric pair found by the project's definition shaded (cf. the paper's Figure 5,
whose sequence is not public).*

How much does the count depend on the definition? The table below counts, for the three
schemes the paper counts, under the default (`point`) and two other readings of the prose:
`mirror` (the second window retraces the first: a reciprocating motion) and `negated-copy`
(the second window repeats the first with reversed senses), each for all relations and for
relations across axes only, at the default half-width N/8. No single definition gives the
paper's 8, 4 and 12 for the reconstructed schemes — which may say as much about the
reconstructions as about the definitions, since the paper's sequences are not public."""),
code("""odd_symmetry_definitions_table()"""),
md("""## The paper's statements against the computed properties (claims 1-3)

Properties are computed from the physical motion: the compensation period is the smallest
block length N (dividing the number of positions) such that every aligned block of N
positions cancels, over its stops and over its moves, the constant gyro drift and the
scale-factor and installation terms; the dwell-balance period asks only that the dwell
orientations balance ($\\sum C_p^b = 0$ over the block's stops)."""),
code("""pd.DataFrame([{k: v for k, v in scheme_properties(s).items()
               if k not in ("source", "sequence", "aliases")} for s in schemes]).set_index("name")"""),
code("""scheme_claims_table()"""),
md("""Claims 1 and 2 hold for the catalogue schemes. Claim 2 is met by construction for a
reconstructed Option 5 (it was a search constraint), so its agreement says nothing about
the paper's own sequence. Claim 3 depends on a definition the paper does not give; under
the project's definition the counts of the reconstructed Options 2 and 4 are what the table
shows, and where they differ from the paper's 8 and 4 the table says so rather than
adjusting the definition to fit."""),
]
nb = nbf.v4.new_notebook(); nb.cells = cells
nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
nbf.write(nb, "notebooks/01_rotation_schemes.ipynb")
