#!/usr/bin/env bash
# fuzz/seed_corpus.sh RAMPART_BINARY: (re)writes the seed inputs of
# fuzz/corpus/<target>/ from the shipped cases and studies, small
# packings written by `rampart pack`, and the hostile inputs of the
# robustness review (deep TOML, huge counts, subnormal steps, packing
# indices out of range, ...). Inputs the campaign found (crash-*, named by
# what they exercise) stay where they are. Run from anywhere.
set -euo pipefail
rampart=$(realpath "$1")
root=$(cd "$(dirname "$0")/.." && pwd)
corpus="$root/fuzz/corpus"
mkdir -p "$corpus"/{case_loader,study_loader,packing_reader,cli_parser}

# case_loader: every shipped case, then one reproducer per file.
for f in "$root"/cases/*.toml; do
  cp "$f" "$corpus/case_loader/shipped_$(basename "$f")"
done
seed_case() { printf '%b' "$2" > "$corpus/case_loader/repro_$1.toml"; }
python3 -c "print('['+'.'.join(['a']*100000)+']')" > "$corpus/case_loader/repro_deep_table.toml"
python3 -c "print('.'.join(['a']*1000)+' = 1')" > "$corpus/case_loader/repro_deep_dotted_key.toml"
python3 -c "print('x = '+'['*1000+']'*1000)" > "$corpus/case_loader/repro_deep_array.toml"
python3 -c "print('x = '+'{a = '*1000+'1'+'}'*1000)" > "$corpus/case_loader/repro_deep_inline_table.toml"
seed_case seeds_uint32_max '[scene]\nkind = "compare"\n[compare]\nseeds = 4294967295\n'
seed_case seeds_1e9 '[scene]\nkind = "compare"\n[compare]\nseeds = 1000000000\n'
seed_case seeds_float '[compare]\nseeds = 1e9\n'
seed_case travel_1e-300 '[scene]\nkind = "wall"\n[wall]\ntravel_dH = 1e-300\n'
seed_case retired_travel '[scene]\nkind = "wall"\n[wall]\ntravel = 0.05\n'
seed_case dt_subnormal '[scene]\nkind = "wall"\n[dem]\ndt = 5e-324\n'
seed_case velocity_subnormal '[scene]\nkind = "wall"\n[wall]\nvelocity = 5e-324\n'
seed_case platen_velocity_subnormal '[scene]\nkind = "biaxial"\n[biaxial]\nplaten_velocity = 5e-324\n'
seed_case servo_gain_subnormal '[scene]\nkind = "biaxial"\n[biaxial]\nservo_gain = 5e-324\n'
python3 -c "print('[scene]\nkind = \"wall\"\n[output]\nsnapshots = ['+', '.join(str(i/20000) for i in range(1, 20001))+']')" > "$corpus/case_loader/repro_20000_snapshots.toml"
seed_case pack_count_1e9 '[scene]\nkind = "pack"\n[packing]\ncount = 1000000000\n'
seed_case pack_count_wraps '[scene]\nkind = "pack"\n[packing]\ncount = 4294967396\n'
seed_case pack_width_1e308 '[scene]\nkind = "pack"\n[packing]\nwidth = 1e308\n'
seed_case pack_chamfer_tiny_skin '[scene]\nkind = "pack"\n[packing]\nchamfer = 1e-15\nskin = 0.001\n'
seed_case pack_skin_negative '[scene]\nkind = "pack"\n[packing]\nskin = -1.0\n'
seed_case density_subnormal '[scene]\nkind = "dlo-blocks"\n[particles]\ndensity = 5e-324\n'
seed_case surcharge_1e308 '[scene]\nkind = "dlo-blocks"\n[blocks]\nsurcharge = 1e308\n'
seed_case nodes_int32_min '[scene]\nkind = "dlo-wall"\n[dlo]\nnodes = 2147483648\n'
seed_case nodes_wraps '[scene]\nkind = "dlo-wall"\n[dlo]\nnodes = 4294967496\n'
seed_case nodes_1e7 '[scene]\nkind = "dlo-wall"\n[dlo]\nnodes = 10000000\n'
seed_case dlo_height_1e-300 '[scene]\nkind = "dlo-wall"\n[dlo]\nheight = 1e-300\n'
seed_case dlo_height_1e308 '[scene]\nkind = "dlo-wall"\n[dlo]\nheight = 1e308\n'
seed_case dlo_width_negative '[scene]\nkind = "dlo-wall"\n[dlo]\nwidth = -5.0\n'
seed_case footing_default '[scene]\nkind = "dlo-footing"\n'
seed_case blocks_condition_B '[scene]\nkind = "dlo-blocks"\n[wall]\ncondition = "B"\n'
seed_case unknown_kind '[scene]\nkind = "nothing"\n'
seed_case nan_friction '[wall]\nfriction = nan\n'
seed_case inf_height '[dlo]\nheight = inf\n'
seed_case int64_min '[scene]\nseed = -9223372036854775808\n'

# study_loader: the shipped and benchmark studies, then the reproducers.
for f in "$root"/cases/studies/*.toml "$root"/bench/*.toml; do
  grep -q '^\[study\]' "$f" || continue
  cp "$f" "$corpus/study_loader/shipped_$(basename "$f")"
done
seed_study() { printf '%b' "$2" > "$corpus/study_loader/repro_$1.toml"; }
head='[study]\nbase = "../wall.toml"\n'
seed_study set_string "${head}set = \"wall.travel_dH=0.12\"\n"
seed_study slurm_time_int "${head}[slurm]\ntime = 30\n"
seed_study report_x_int "${head}[report]\nx = 3\n"
seed_study slurm_partition_newline "${head}[slurm]\npartition = \"short\\\\n#SBATCH --uid=0\"\n"
# After the study axis-product bound lands:
seed_study axes_product_1e12 "${head}[[axis]]\nkey = \"wall.friction\"\nfrom = 0.0\nto = 0.5\ncount = 1000000\n[[axis]]\nkey = \"wall.travel_dH\"\nfrom = 0.04\nto = 0.2\ncount = 1000000\n"
seed_study axis_count_huge "${head}[[axis]]\nkey = \"scene.seed\"\nfrom = 1\nto = 4294967296\n"
seed_study zip_unequal "${head}combine = \"zip\"\n[[axis]]\nkey = \"wall.friction\"\nvalues = [0.1, 0.2]\n[[axis]]\nkey = \"scene.seed\"\nvalues = [1]\n"
seed_study missing_base '[study]\nbase = "../no_such_case.toml"\n'
seed_study base_is_folder '[study]\nbase = "."\n'
python3 -c "print('[study]\nbase = \"../wall.toml\"\n'+'.'.join(['a']*100000)+' = 1')" > "$corpus/study_loader/repro_deep_dotted_key.toml"

# packing_reader: small packings of `rampart pack`, then the reproducers.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$rampart" pack --domain 3 2 --count 20 --chamfer 0.1 --out "$tmp/p60" >/dev/null 2>&1
"$rampart" pack --domain 2 1 --count 12 --out "$tmp/p12" >/dev/null 2>&1
"$rampart" pack --domain 3 2 --count 30 --skin 0.002 --out "$tmp/p30" >/dev/null 2>&1
"$rampart" pack --domain 1 1 --count 4 --out "$tmp/p4" >/dev/null 2>&1
"$rampart" pack --domain 2 1 --count 6 --chamfer 0.1 --skin 0.001 --out "$tmp/p6" >/dev/null 2>&1
cp "$tmp/p60/packing.json" "$corpus/packing_reader/pack_20_chamfered.json"
cp "$tmp/p12/packing.json" "$corpus/packing_reader/pack_12.json"
cp "$tmp/p30/packing.json" "$corpus/packing_reader/pack_30_skin.json"
cp "$tmp/p4/packing.json" "$corpus/packing_reader/pack_4.json"
cp "$tmp/p6/packing.json" "$corpus/packing_reader/pack_6_chamfered_skin.json"
python3 - "$corpus/packing_reader" <<'PY'
import json, sys, copy
out = sys.argv[1]
good = json.load(open(out + "/pack_12.json"))
def kept(doc):
    for i, c in enumerate(doc["contacts"]):
        if c["edge_a"] >= 0 and c["edge_b"] >= 0:
            return i
    return 0
def write(name, doc):
    open(out + "/repro_" + name + ".json", "w").write(json.dumps(doc))
i = kept(good)
for name, value in [("edge_a_1000000", 1000000), ("edge_a_100", 100), ("edge_a_negative", -2)]:
    d = copy.deepcopy(good); d["contacts"][i]["edge_a"] = value; write(name, d)
d = copy.deepcopy(good); d["contacts"][i]["a"] = 1 << 40; write("contact_cell_huge", d)
d = copy.deepcopy(good)
for v in d["cells"][5]["vertices"]: v[0] += 1000
write("cell_outside_domain", d)
d = copy.deepcopy(good); d["chamfer"] = -0.1; write("negative_chamfer", d)
d = copy.deepcopy(good); d["cells"][0]["vertices"][0] = [1e308, 1e308]; write("vertex_1e308", d)
d = copy.deepcopy(good); d["cells"][0]["vertices"].reverse(); write("clockwise_cell", d)
d = copy.deepcopy(good); d["cells"][1] = copy.deepcopy(d["cells"][0]); write("duplicate_cell", d)
d = copy.deepcopy(good); d["version"] = 2; write("version_2", d)
d = copy.deepcopy(good); d["cells"] = "none"; write("cells_not_array", d)
d = copy.deepcopy(good); d["cells"][0]["vertices"] = [[0, 0]]; write("one_vertex", d)
d = copy.deepcopy(good); d["domain"]["x1"] = d["domain"]["x0"]; write("empty_domain", d)
d = {"format": "rampart.packing", "version": 1, "domain": {"x0": 0, "y0": 0, "x1": 1, "y1": 1},
     "particles": [{"id": 0, "shape": "disc", "position": [0.5, 0.5], "angle": 0, "radius": 0.1},
                   {"id": 1, "shape": "polygon", "position": [0.2, 0.2], "angle": 1,
                    "vertices": [[0, 0], [0.1, 0], [0, 0.1]]}]}
write("particle_list", d)
d2 = copy.deepcopy(d); d2["particles"][0]["radius"] = -1; write("particle_negative_radius", d2)
open(out + "/repro_deep_array.json", "w").write("[" * 100000 + "]" * 100000)
PY

# cli_parser: one command line per file, arguments on separate lines.
seed_cli() { printf '%b' "$2" > "$corpus/cli_parser/$1.args"; }
seed_cli run_default 'run\n--out\no\n'
seed_cli run_wall 'run\ncases/wall.toml\n--out\no\n--set\nwall.travel_dH=0.12\n'
seed_cli run_deep 'run\ncases/no_such.toml\n--out\no\n'
seed_cli compare_seeds 'compare\n--case\ncases/compare.toml\n--seeds\n4294967295\n--out\no\n'
seed_cli compare_set_seeds 'compare\n--case\ncases/compare.toml\n--set\ncompare.seeds=1000000000\n--out\no\n'
seed_cli dem_wall_travel 'dem\nwall\n--case\ncases/wall.toml\n--set\nwall.travel_dH=1e-300\n--out\no\n'
seed_cli dem_wall_dt 'dem\nwall\n--case\ncases/wall.toml\n--set\ndem.dt=5e-324\n--out\no\n'
seed_cli dem_biaxial_servo 'dem\nbiaxial\n--case\ncases/biaxial.toml\n--set\nbiaxial.servo_gain=5e-324\n--out\no\n'
seed_cli dlo_wall_nodes_1e7 'dlo\nwall\n--phi\n30\n--delta\n20\n--height\n1\n--condition\nA\n--mode\npassive\n--nodes\n10000000\n--out\no\n'
seed_cli dlo_wall_nodes_int32 'dlo\nwall\n--phi\n30\n--delta\n20\n--height\n1\n--condition\nA\n--mode\npassive\n--nodes\n2147483648\n--out\no\n'
seed_cli dlo_wall_nodes_wraps 'dlo\nwall\n--phi\n30\n--delta\n20\n--height\n1\n--condition\nA\n--mode\npassive\n--nodes\n4294967496\n--out\no\n'
seed_cli dlo_wall_width_tiny 'dlo\nwall\n--phi\n30\n--delta\n20\n--height\n1\n--width\n1e-6\n--condition\nA\n--mode\npassive\n--out\no\n'
seed_cli dlo_wall_gamma 'dlo\nwall\n--phi\n30\n--delta\n20\n--height\n1\n--gamma\n1e308\n--condition\nA\n--mode\npassive\n--out\no\n'
seed_cli dlo_wall_height_0 'dlo\nwall\n--phi\n30\n--delta\n20\n--height\n0\n--condition\nA\n--mode\npassive\n--out\no\n'
seed_cli dlo_wall_height_huge 'dlo\nwall\n--phi\n30\n--delta\n20\n--height\n1e308\n--condition\nA\n--mode\npassive\n--out\no\n'
seed_cli dlo_wall_width_negative 'dlo\nwall\n--phi\n30\n--delta\n20\n--height\n1\n--width\n-5\n--condition\nA\n--mode\npassive\n--out\no\n'
seed_cli dlo_footing 'dlo\nfooting\n--out\no\n'
seed_cli dlo_blocks_B 'dlo\nblocks\n--condition\nB\n--out\no\n'
seed_cli pack_chamfer_skin 'pack\n--chamfer\n1e-15\n--skin\n0.001\n--out\no\n'
seed_cli pack_count_huge 'pack\n--count\n4294967396\n--out\no\n'
seed_cli sweep_study 'sweep\ncases/studies/smooth_wall_seeds_quick.toml\n--out\no\n'
seed_cli sweep_shard 'sweep\ncases/studies/smooth_wall_seeds_quick.toml\n--shard\n3/2\n--out\no\n'
seed_cli theory 'theory\n--phi\n30\n--delta\n20\n'
seed_cli tradeoff 'bench\ntradeoff\n--budget\n-1\n--out\no\n'
seed_cli help '--help\n'
seed_cli version '--version\n'
seed_cli nul_separated 'run\0cases/wall.toml\0--set\0wall.friction=nan\0'
