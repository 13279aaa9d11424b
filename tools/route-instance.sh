#!/usr/bin/env bash
# route-instance.sh LOOPS TRAINS > problem.pddl
# A hand-built route-mode railway instance, until the generator of the DART-model issue exists:
# a single-track line with LOOPS passing loops (junction, main and siding track, junction),
# trains entering from both ends (odd trains eastbound, even westbound), each boarding at two
# loops' main platforms, so trains must meet and pass in the loops. Every train has
# train-not-blocked and engine-not-damaged facts for every point. For domains/railway/domain.pddl.
set -euo pipefail
[ $# -eq 2 ] && [ "$1" -ge 2 ] || { echo "usage: $0 LOOPS TRAINS (LOOPS >= 2: each train stops at two loops)" >&2; exit 2; }
L=$1; T=$2; half=$(( (T + 1) / 2 ))
pts=""; for k in $(seq 1 $half); do pts+=" w$k e$k"; done
for i in $(seq 1 $L); do pts+=" jw$i je$i m$i s$i"; done
echo "(define (problem route-$L-$T) (:domain railway)"
echo "  (:objects$pts - track-point"
printf "    "; for t in $(seq 1 $T); do printf "t$t "; done; echo "- train"
printf "    "; for i in $(seq 1 $L); do printf "st$i "; done; echo "- station"
echo "    broad - gauge-type)"
echo "  (:init (= (turnout-time) 1)"
seg() { # a b length connected?
  echo "    (track-accessible $1 $2) (track-accessible $2 $1) (track-clear $1 $2) (track-clear $2 $1)"
  echo "    (track-gauge $1 $2 broad) (track-gauge $2 $1 broad) (= (distance $1 $2) $3) (= (distance $2 $1) $3)"
  echo "    (= (slowdown $1 $2) 0) (= (slowdown $2 $1) 0)"
  if [ "$4" = 1 ]; then echo "    (connected $1 $2) (connected $2 $1)"; else echo "    (not-connected $1 $2) (not-connected $2 $1)"; fi
}
for k in $(seq 2 $half); do seg w$k w$((k-1)) 3 1; seg e$k e$((k-1)) 3 1; done
seg w1 jw1 20 1; seg je$L e1 20 1
for i in $(seq 1 $L); do
  seg jw$i m$i 5 1; seg m$i je$i 5 1; seg jw$i s$i 5 0; seg s$i je$i 5 0
  echo "    (junction-point jw$i) (junction-point je$i) (platform-at m$i st$i) (platform-at s$i st$i)"
  echo "    (turnout-alternatives jw$i m$i s$i) (turnout-alternatives jw$i s$i m$i) (turnout-alternatives je$i m$i s$i) (turnout-alternatives je$i s$i m$i)"
  [ $i -lt $L ] && seg je$i jw$((i+1)) 20 1
done
occupied=""
for t in $(seq 1 $T); do
  k=$(( (t + 1) / 2 ))
  if [ $((t % 2)) = 1 ]; then start=w$k; else start=e$k; fi
  occupied+=" $start"
  echo "    (train-at t$t $start) (train-gauge t$t broad) (= (train-speed t$t) 1.$((t % 3)))"
  for p in $pts; do echo "    (train-not-blocked t$t $p) (engine-not-damaged t$t $p)"; done
  a=$(( (t % L) + 1 )); b=$(( ((t + L/2) % L) + 1 )); [ $a = $b ] && b=$(( (a % L) + 1 ))
  for i in $a $b; do echo "    (boarding-point t$t m$i) (boarding-point t$t s$i) (= (boarding-time t$t st$i) 2)"; done
  echo "    ; stops $a $b"
done
for p in $pts; do case " $occupied " in *" $p "*) ;; *) echo "    (free $p)";; esac; done
echo "  )"
echo "  (:goal (and"
for t in $(seq 1 $T); do
  k=$(( (t + 1) / 2 )); if [ $((t % 2)) = 1 ]; then far=e1; else far=w1; fi
  a=$(( (t % L) + 1 )); b=$(( ((t + L/2) % L) + 1 )); [ $a = $b ] && b=$(( (a % L) + 1 ))
  echo "    (passengers-boarded t$t m$a) (passengers-boarded t$t m$b)"
done
echo "  )))"
