#!/bin/sh
# The README's figures, from the shipped studies: one of each kind, copied here from the reports
# of sections 5.1 and 5.2, of the K_PC sweep and of the 3-D study (docs/validation.md). Run from anywhere after building:
#   docs/figures/make_figures.sh
set -eu
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for study in section_5_1 section_5_2 kpc_sweep_5_1 config1_3d; do
  ./build/railsim report "studies/$study.toml" --out "$tmp/$study" >/dev/null
done
copy() { cp "$tmp/$1/$2.png" "docs/figures/$1_$2.png"; }
for figure in mode_shapes critical_velocity frf_130kmh frf_wavelength damper_curve_skyhook \
              damper_forces_skyhook bending_acc_130kmh psd_support_130kmh rms_130kmh; do
  copy section_5_1 "$figure"
done
copy section_5_2 airspring
copy section_5_2 frf_wavelength
copy kpc_sweep_5_1 kpc_sweep_1
copy kpc_sweep_5_1 kpc_sweep_psd_1
for figure in lateral_stability psd_lateral_180kmh lateral_acc_180kmh; do
  copy config1_3d "$figure"
done
echo "wrote $(ls docs/figures/*.png | wc -l) figures to docs/figures/"
