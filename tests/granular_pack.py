"""The scene the tests of fix dt/reset, store/state, vector, adapt and halt share: two types of
grains on a simple cubic lattice falling onto a wall in a box periodic in x and y, with random
velocities, the given pair and wall model, integrated by nve/sphere under gravity."""


def falling_pack(model: str = "hooke/history", size: float = 5.0, spacing: float = 1.2,
                 small: float = 0.9) -> str:
    """The deck's head: types 1 and 2 (half each, group ``small`` is type 2 of diameter
    ``small``), diameter 1 otherwise, density 1, fixes 1 (nve/sphere), 2 (gravity), 3 (the
    wall at z = 0 and z = 8)."""
    return f"""atom_style sphere
boundary p p f
comm_modify vel yes
region box block 0 {size} 0 {size} 0 8 units box
create_box 2 box
lattice sc {spacing}
region inner block 0 {size} 0 {size} 0.7 8 units box
create_atoms 1 region inner
set group all type/fraction 2 0.5 77
set group all diameter 1.0
set type 2 diameter {small}
set group all density 1.0
group small type 2
velocity all create 0.5 4928 loop geom
pair_style gran/{model} 2000 NULL 50 NULL 0.5 1
pair_coeff * *
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
fix 3 all wall/gran {model} 2000 NULL 50 NULL 0.5 1 zplane 0 8
"""
