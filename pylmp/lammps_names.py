"""Names LAMMPS knows (22 Jul 2025 build from PyPI: ``lmp -h`` plus the commands built into
src/input.cpp), so an unsupported name is reported as "LAMMPS has it, pylmp does not"."""

LAMMPS_COMMANDS = frozenset("""
angle_coeff angle_style angle_write atom_modify atom_style balance bond_coeff bond_style
bond_write boundary box change_box clear comm_modify comm_style compute compute_modify
create_atoms create_bonds create_box delete_atoms delete_bonds dielectric dihedral_coeff
dihedral_style dihedral_write dimension displace_atoms dump dump_modify dynamical_matrix echo
fitpod fix fix_modify geturl group group2ndx hyper if improper_coeff improper_style include
info jump kim_init kim_interactions kim_param kim_property kim_query kspace_modify
kspace_style label labelmap lattice log mass message min_modify min_style minimize molecule
ndx2group neb neb/spin neigh_modify neighbor newton next package pair_coeff pair_modify
pair_style pair_write partition plugin prd print processors python quit read_data read_dump
read_restart region region2vmd replicate rerun reset_atom_ids reset_ids reset_mol_ids
reset_timestep restart run run_style server set shell special_bonds suffix tad temper
temper/grem temper/npt thermo thermo_modify thermo_style third_order timer timestep uncompute
undump unfix units variable velocity write_coeff write_data write_dump write_restart
""".split())

LAMMPS_STYLES = {
    "atom": frozenset("""
amoeba angle atomic body bond bpm/sphere charge dielectric dipole dpd edpd electron ellipsoid
full hybrid line mdpd molecular oxdna peri rheo rheo/thermal smd sph sphere spin tdpd template
tri
""".split()),
    "run_style": frozenset("""
respa respa/omp verlet verlet/split
""".split()),
    "min_style": frozenset("""
cg fire fire/old hftn quickmin sd spin spin/cg spin/lbfgs
""".split()),
    "pair": frozenset("""
adp adp/omp agni agni/omp aip/water/2dm aip/water/2dm/opt airebo airebo/morse airebo/morse/omp
airebo/omp amoeba atm beck beck/omp body/nparticle body/rounded/polygon
body/rounded/polyhedron bop born born/coul/dsf born/coul/dsf/cs born/coul/long
born/coul/long/cs born/coul/long/omp born/coul/msm born/coul/msm/omp born/coul/wolf
born/coul/wolf/cs born/coul/wolf/omp born/gauss born/omp bpm/spring brownian brownian/omp
brownian/poly brownian/poly/omp buck buck/coul/cut buck/coul/cut/omp buck/coul/long
buck/coul/long/cs buck/coul/long/omp buck/coul/msm buck/coul/msm/omp buck/long/coul/long
buck/long/coul/long/omp buck/mdf buck/omp buck6d/coul/gauss/dsf buck6d/coul/gauss/long colloid
colloid/omp comb comb/omp comb3 cosine/squared coul/ctip coul/cut coul/cut/dielectric
coul/cut/global coul/cut/global/omp coul/cut/omp coul/cut/soft coul/cut/soft/omp coul/debye
coul/debye/omp coul/diel coul/diel/omp coul/dsf coul/dsf/omp coul/exclude coul/long
coul/long/cs coul/long/dielectric coul/long/omp coul/long/soft coul/long/soft/omp coul/msm
coul/msm/omp coul/shield coul/slater/cut coul/slater/long coul/streitz coul/tt coul/wolf
coul/wolf/cs coul/wolf/omp dispersion/d3 dpd dpd/coul/slater/long dpd/ext dpd/ext/omp
dpd/ext/tstat dpd/ext/tstat/omp dpd/fdt dpd/fdt/energy dpd/omp dpd/tstat dpd/tstat/omp drip
dsmc e3b eam eam/alloy eam/alloy/omp eam/alloy/opt eam/cd eam/cd/old eam/fs eam/fs/omp
eam/fs/opt eam/he eam/omp eam/opt edip edip/multi edip/omp edpd eff/cut eim eim/omp exp6/rx
extep gauss gauss/cut gauss/cut/omp gauss/omp gayberne gayberne/omp gran/hertz/history
gran/hertz/history/omp gran/hooke gran/hooke/history gran/hooke/history/omp gran/hooke/omp
granular gw gw/zbl harmonic/cut harmonic/cut/omp hbond/dreiding/lj
hbond/dreiding/lj/angleoffset hbond/dreiding/lj/angleoffset/omp hbond/dreiding/lj/omp
hbond/dreiding/morse hbond/dreiding/morse/angleoffset hbond/dreiding/morse/angleoffset/omp
hbond/dreiding/morse/omp hippo hybrid hybrid/molecular hybrid/molecular/omp hybrid/omp
hybrid/overlay hybrid/overlay/omp hybrid/scaled hybrid/scaled/omp ilp/graphene/hbn
ilp/graphene/hbn/opt ilp/tmd ilp/tmd/opt kolmogorov/crespi/full kolmogorov/crespi/z lcbop
lebedeva/z lennard/mdf lepton lepton/coul lepton/coul/omp lepton/omp lepton/sphere
lepton/sphere/omp line/lj list lj/charmm/coul/charmm lj/charmm/coul/charmm/implicit
lj/charmm/coul/charmm/implicit/omp lj/charmm/coul/charmm/omp lj/charmm/coul/long
lj/charmm/coul/long/omp lj/charmm/coul/long/opt lj/charmm/coul/long/soft
lj/charmm/coul/long/soft/omp lj/charmm/coul/msm lj/charmm/coul/msm/omp
lj/charmmfsw/coul/charmmfsh lj/charmmfsw/coul/long lj/class2 lj/class2/coul/cut
lj/class2/coul/cut/omp lj/class2/coul/cut/soft lj/class2/coul/long lj/class2/coul/long/cs
lj/class2/coul/long/omp lj/class2/coul/long/soft lj/class2/omp lj/class2/soft lj/cubic
lj/cubic/omp lj/cut lj/cut/coul/cut lj/cut/coul/cut/dielectric lj/cut/coul/cut/dielectric/omp
lj/cut/coul/cut/omp lj/cut/coul/cut/soft lj/cut/coul/cut/soft/omp lj/cut/coul/debye
lj/cut/coul/debye/dielectric lj/cut/coul/debye/dielectric/omp lj/cut/coul/debye/omp
lj/cut/coul/dsf lj/cut/coul/dsf/omp lj/cut/coul/long lj/cut/coul/long/cs
lj/cut/coul/long/dielectric lj/cut/coul/long/dielectric/omp lj/cut/coul/long/omp
lj/cut/coul/long/opt lj/cut/coul/long/soft lj/cut/coul/long/soft/omp lj/cut/coul/msm
lj/cut/coul/msm/dielectric lj/cut/coul/msm/omp lj/cut/coul/wolf lj/cut/coul/wolf/omp
lj/cut/dipole/cut lj/cut/dipole/cut/omp lj/cut/dipole/long lj/cut/omp lj/cut/opt lj/cut/soft
lj/cut/soft/omp lj/cut/sphere lj/cut/sphere/omp lj/cut/thole/long lj/cut/thole/long/omp
lj/cut/tip4p/cut lj/cut/tip4p/cut/omp lj/cut/tip4p/long lj/cut/tip4p/long/omp
lj/cut/tip4p/long/opt lj/cut/tip4p/long/soft lj/cut/tip4p/long/soft/omp lj/expand
lj/expand/coul/long lj/expand/omp lj/expand/sphere lj/expand/sphere/omp lj/gromacs
lj/gromacs/coul/gromacs lj/gromacs/coul/gromacs/omp lj/gromacs/omp lj/long/coul/long
lj/long/coul/long/dielectric lj/long/coul/long/omp lj/long/coul/long/opt lj/long/dipole/long
lj/long/tip4p/long lj/long/tip4p/long/omp lj/mdf lj/pirani lj/pirani/omp lj/relres
lj/relres/omp lj/sdk lj/sdk/coul/long lj/sdk/coul/long/omp lj/sdk/coul/msm lj/sdk/coul/msm/omp
lj/sdk/omp lj/sf lj/sf/dipole/sf lj/sf/dipole/sf/omp lj/sf/omp lj/smooth lj/smooth/linear
lj/smooth/linear/omp lj/smooth/omp lj/spica lj/spica/coul/long lj/spica/coul/long/omp
lj/spica/coul/msm lj/spica/coul/msm/omp lj/spica/omp lj/switch3/coulgauss/long lj96/cut
lj96/cut/omp local/density lubricate lubricate/omp lubricate/poly lubricate/poly/omp
lubricateU lubricateU/poly mdpd mdpd/rhosum meam meam/c meam/ms meam/spline meam/spline/omp
meam/sw/spline mesocnt mesocnt/viscous mesont/tpm mie/cut mliap mm3/switch3/coulgauss/long
momb morse morse/omp morse/opt morse/smooth/linear morse/smooth/linear/omp morse/soft
multi/lucy multi/lucy/rx nb3b/harmonic nb3b/screened nm/cut nm/cut/coul/cut
nm/cut/coul/cut/omp nm/cut/coul/long nm/cut/coul/long/omp nm/cut/omp nm/cut/split
oxdna/coaxstk oxdna/excv oxdna/hbond oxdna/stk oxdna/xstk oxdna2/coaxstk oxdna2/dh oxdna2/excv
oxdna2/hbond oxdna2/stk oxdna2/xstk oxrna2/coaxstk oxrna2/dh oxrna2/excv oxrna2/hbond
oxrna2/stk oxrna2/xstk pedone pedone/omp peri/eps peri/lps peri/lps/omp peri/pmb peri/pmb/omp
peri/ves pod polymorphic reax reax/c reaxff reaxff/omp rebo rebo/omp rebomos rebomos/omp
resquared resquared/omp rheo rheo/solid saip/metal saip/metal/opt sdpd/taitwater/isothermal
smd/hertz smd/tlsph smd/tri_surface smd/ulsph snap soft soft/omp sph/heatconduction
sph/idealgas sph/lj sph/rhosum sph/taitwater sph/taitwater/morris spin/dipole/cut
spin/dipole/long spin/dmi spin/exchange spin/exchange/biquadratic spin/magelec spin/neel srp
srp/react sw sw/angle/table sw/mod sw/mod/omp sw/omp table table/omp table/rx tdpd tersoff
tersoff/mod tersoff/mod/c tersoff/mod/c/omp tersoff/mod/omp tersoff/omp tersoff/table
tersoff/table/omp tersoff/zbl tersoff/zbl/omp thole threebody/table tip4p/cut tip4p/cut/omp
tip4p/long tip4p/long/omp tip4p/long/soft tip4p/long/soft/omp tracker tri/lj uf3 ufm ufm/omp
ufm/opt vashishta vashishta/omp vashishta/table vashishta/table/omp wf/cut ylz yukawa
yukawa/colloid yukawa/colloid/omp yukawa/omp zbl zbl/omp zero
""".split()),
    "bond": frozenset("""
bpm/rotational bpm/spring bpm/spring/plastic class2 class2/omp fene fene/expand
fene/expand/omp fene/nm fene/omp gaussian gromos gromos/omp harmonic harmonic/omp
harmonic/restrain harmonic/shift harmonic/shift/cut harmonic/shift/cut/omp harmonic/shift/omp
hybrid lepton lepton/omp mesocnt mm3 morse morse/omp nonlinear nonlinear/omp oxdna/fene
oxdna2/fene oxrna2/fene quartic quartic/omp rheo/shell special table table/omp zero
""".split()),
    "angle": frozenset("""
amoeba charmm charmm/omp class2 class2/omp class2/p6 cosine cosine/buck6d cosine/delta
cosine/delta/omp cosine/omp cosine/periodic cosine/periodic/omp cosine/shift cosine/shift/exp
cosine/shift/exp/omp cosine/shift/omp cosine/squared cosine/squared/omp
cosine/squared/restricted cosine/squared/restricted/omp cross dipole dipole/omp fourier
fourier/omp fourier/simple fourier/simple/omp gaussian harmonic harmonic/omp hybrid lepton
lepton/omp mesocnt mm3 mwlc quartic quartic/omp sdk sdk/omp spica spica/omp table table/omp
zero
""".split()),
    "dihedral": frozenset("""
charmm charmm/omp charmmfsw class2 class2/omp cosine/shift/exp cosine/shift/exp/omp
cosine/squared/restricted fourier fourier/omp harmonic harmonic/omp helix helix/omp hybrid
lepton lepton/omp multi/harmonic multi/harmonic/omp nharmonic nharmonic/omp opls opls/omp
quadratic quadratic/omp spherical table table/cut table/omp zero
""".split()),
    "improper": frozenset("""
amoeba class2 class2/omp cossq cossq/omp cvff cvff/omp distance distharm fourier fourier/omp
harmonic harmonic/omp hybrid inversion/harmonic ring ring/omp sqdistharm umbrella umbrella/omp
zero
""".split()),
    "kspace": frozenset("""
ewald ewald/dipole ewald/dipole/spin ewald/disp ewald/disp/dipole ewald/electrode ewald/omp
msm msm/cg msm/cg/omp msm/dielectric msm/omp pppm pppm/cg pppm/cg/omp pppm/dielectric
pppm/dipole pppm/dipole/spin pppm/disp pppm/disp/dielectric pppm/disp/omp pppm/disp/tip4p
pppm/disp/tip4p/omp pppm/electrode pppm/omp pppm/stagger pppm/tip4p pppm/tip4p/omp zero
""".split()),
    "fix": frozenset("""
accelerate/cos acks2/reax acks2/reaxff adapt adapt/fep add/heat addforce addtorque alchemy
amoeba/bitorsion amoeba/pitorsion append/atoms atom/swap ave/atom ave/chunk ave/correlate
ave/correlate/long ave/grid ave/histo ave/histo/weight ave/moments ave/spatial
ave/spatial/sphere ave/time aveforce balance bocs bond/break bond/create bond/create/angle
bond/react bond/swap box/relax brownian brownian/asphere brownian/sphere charge/regulation
cmap colvars controller damping/cundall deform deform/pressure deposit dpd/energy drag drude
drude/transform/direct drude/transform/inverse dt/reset edpd/source efield efield/lepton
efield/tip4p ehex electrode/conp electrode/conq electrode/thermo electron/stopping
electron/stopping/fit enforce2d eos/cv eos/table eos/table/rx evaporate external ffl
filter/corotate flow/gauss freeze gcmc gjf gld gle gravity gravity/omp grem halt heat
heat/flow hmc hyper/global hyper/local imd indent ipi langevin langevin/drude langevin/eff
langevin/spin lb/pc lb/rigid/pc/sphere lineforce meso/move mol/swap momentum momentum/chunk
move msst mvv/dpd mvv/edpd mvv/tdpd neb neb/spin neighbor/swap nonaffine/displacement nph
nph/asphere nph/asphere/omp nph/body nph/eff nph/omp nph/sphere nph/sphere/omp nphug npt
npt/asphere npt/asphere/omp npt/body npt/cauchy npt/eff npt/omp npt/sphere npt/sphere/omp
npt/uef numdiff numdiff/virial nve nve/asphere nve/asphere/noforce nve/body nve/bpm/sphere
nve/dot nve/dotc/langevin nve/eff nve/limit nve/line nve/noforce nve/omp nve/sphere
nve/sphere/omp nve/spin nve/tri nvk nvt nvt/asphere nvt/asphere/omp nvt/body nvt/eff nvt/omp
nvt/sllod nvt/sllod/eff nvt/sllod/omp nvt/sphere nvt/sphere/omp nvt/uef oneway orient/bcc
orient/eco orient/fcc pafi pair phonon pimd pimd/langevin pimd/langevin/bosonic pimd/nvt
pimd/nvt/bosonic planeforce poems polarize/bem/gmres polarize/bem/icc polarize/functional pour
precession/spin press/berendsen press/langevin print propel/self property/atom qeq/comb
qeq/comb/omp qeq/ctip qeq/dynamic qeq/fire qeq/point qeq/reax qeq/reax/omp qeq/reaxff
qeq/reaxff/omp qeq/rel/reaxff qeq/shielded qeq/slater qtpie/reaxff rattle reax/c/bonds
reax/c/species reaxff/bonds reaxff/species recenter restrain rheo rheo/oxidation rheo/pressure
rheo/thermal rheo/viscosity rhok rigid rigid/meso rigid/nph rigid/nph/omp rigid/nph/small
rigid/npt rigid/npt/omp rigid/npt/small rigid/nve rigid/nve/omp rigid/nve/small rigid/nvt
rigid/nvt/omp rigid/nvt/small rigid/omp rigid/small rigid/small/omp rx saed/vtk set setforce
setforce/spin sgcmc shake shardlow smd smd/adjust_dt smd/integrate_tlsph smd/integrate_ulsph
smd/move_tri_surf smd/setvel smd/wall_surface sph sph/stationary spring spring/chunk spring/rg
spring/self srd store/force store/state tdpd/source temp/berendsen temp/csld temp/csvr
temp/rescale temp/rescale/eff tfmc tgnpt/drude tgnvt/drude thermal/conductivity ti/spring tmd
ttm ttm/grid ttm/mod tune/kspace vector viscosity viscous viscous/sphere wall/body/polygon
wall/body/polyhedron wall/colloid wall/ees wall/flow wall/gran wall/gran/region wall/harmonic
wall/lepton wall/lj1043 wall/lj126 wall/lj93 wall/morse wall/piston wall/reflect
wall/reflect/stochastic wall/region wall/region/ees wall/srd wall/table widom
""".split()),
    "compute": frozenset("""
ackland/atom adf aggregate/atom angle angle/local angmom/chunk ave/sphere/atom basal/atom
body/local bond bond/local born/matrix centro/atom centroid/stress/atom chunk/atom
chunk/spread/atom cluster/atom cna/atom cnp/atom com com/chunk composition/atom contact/atom
coord/atom count/type damage/atom dihedral dihedral/local dilatation/atom dipole dipole/chunk
dipole/tip4p dipole/tip4p/chunk displace/atom dpd dpd/atom edpd/temp/atom efield/atom
efield/wolf/atom entropy/atom erotate/asphere erotate/rigid erotate/sphere erotate/sphere/atom
event/displace fabric fep fep/ta force/tally fragment/atom gaussian/grid/local global/atom
group/group gyration gyration/chunk gyration/shape gyration/shape/chunk heat/flux
heat/flux/tally heat/flux/virial/tally hexorder/atom hma improper improper/local inertia/chunk
ke ke/atom ke/atom/eff ke/eff ke/rigid mesont mliap momentum msd msd/chunk msd/nongauss
nbond/atom omega/chunk orientorder/atom pair pair/local pe pe/atom pe/mol/tally pe/tally
plasticity/atom pod/atom pod/global pod/local podd/atom pressure pressure/alchemy
pressure/cylinder pressure/uef property/atom property/chunk property/grid property/local
rattlers/atom rdf reaxff/atom reduce reduce/chunk reduce/region rheo/property/atom rigid/local
saed slcsa/atom slice smd/contact/radius smd/damage smd/hourglass/error smd/internal/energy
smd/plastic/strain smd/plastic/strain/rate smd/rho smd/tlsph/defgrad smd/tlsph/dt
smd/tlsph/num/neighs smd/tlsph/shape smd/tlsph/strain smd/tlsph/strain/rate smd/tlsph/stress
smd/triangle/vertices smd/ulsph/effm smd/ulsph/num/neighs smd/ulsph/strain
smd/ulsph/strain/rate smd/ulsph/stress smd/vol sna/atom sna/grid sna/grid/local snad/atom snap
snav/atom sph/e/atom sph/rho/atom sph/t/atom spin stress/atom stress/cartesian stress/cylinder
stress/mop stress/mop/profile stress/spherical stress/tally tdpd/cc/atom temp temp/asphere
temp/body temp/chunk temp/com temp/cs temp/deform temp/deform/eff temp/drude temp/eff
temp/partial temp/profile temp/ramp temp/region temp/region/eff temp/rotate temp/sphere
temp/uef ti torque/chunk vacf vacf/chunk vcm/chunk viscosity/cos voronoi/atom xrd
""".split()),
    "region": frozenset("""
block cone cylinder ellipsoid intersect plane prism sphere union
""".split()),
    "dump": frozenset("""
atom atom/gz atom/mpiio cfg cfg/gz cfg/mpiio cfg/uef custom custom/gz custom/mpiio dcd extxyz
grid grid/vtk image local local/gz movie xtc xyz xyz/gz xyz/mpiio yaml
""".split()),
}
