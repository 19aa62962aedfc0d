#!/bin/sh
# The delay/noise sweep of README.md: runs hexapod_delay.chitin with every
# femur angle and velocity input delayed by DELAY and the gaussian noise of
# all 18 angle inputs set to NOISE, and prints speed, lateral drift, tilt and
# whether the robot fell, one line per setting.
#
#   examples/hexapod-delay/sweep.sh path/to/chitin [outdir] [duration]
set -e
CHITIN=${1:?usage: sweep.sh path/to/chitin [outdir] [duration]}
OUT=${2:-hexapod-sweep}
DURATION=${3:-10}
HERE=$(cd "$(dirname "$0")" && pwd)
JOINTS="lf lm lr rf rm rr"
printf '%-8s %-6s %12s %10s %10s %10s %s\n' delay noise "speed[BL/s]" "drift[m]" "tilt[deg]" "minz[m]" fell
for noise in 0.01 0.05 0.1; do
  for delay in 4 8 16 24 32; do
    sets=""
    for leg in $JOINTS; do
      sets="$sets --set simplebot.${leg}_femur.angle.delay=${delay}ms --set simplebot.${leg}_femur.velocity.delay=${delay}ms"
      for j in coxa femur tibia; do sets="$sets --set simplebot.${leg}_${j}.angle.noiseamplitude=${noise}"; done
    done
    dir="$OUT/d${delay}_n${noise}"
    mkdir -p "$dir"
    "$CHITIN" run "$HERE/hexapod_delay.chitin" --quiet --force --duration "$DURATION" --out "$dir" $sets
    awk -F, -v d="$delay" -v n="$noise" '
      NR == 1 { for (i = 1; i <= NF; ++i) { name = $i; sub(/ \[.*/, "", name); col[name] = i }; next }
      { x = $col["simplebot.base.Body_Position.x"]; y = $col["simplebot.base.Body_Position.y"];
        z = $col["simplebot.base.Body_Position.z"]; t = $col["time"];
        qx = $col["simplebot.base.Body_Orientation.x"]; qy = $col["simplebot.base.Body_Orientation.y"];
        if (NR == 2) { x0 = x; y0 = y; minz = z; tilt = 0 }
        c = 1 - 2 * (qx * qx + qy * qy); if (c > 1) c = 1; if (c < -1) c = -1;
        a = atan2(sqrt(1 - c * c), c) * 180 / 3.14159265358979;
        if (a > tilt) tilt = a; if (z < minz) minz = z; x1 = x; y1 = y; t1 = t }
      END { fell = (tilt > 45 || minz < 0.04) ? "yes" : "no";
            printf "%-8s %-6s %12.3f %10.3f %10.1f %10.3f %s\n", d "ms", n, (x1 - x0) / t1 / 0.30, y1 - y0, tilt, minz, fell }' "$dir/body.csv"
  done
done
