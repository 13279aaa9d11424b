#pragma once

// Small temporal fixtures with known optimal makespans, for the planner's and the encodings'
// tests.

#include <stdexcept>
#include <string>
#include <vector>

namespace dartplan::testing {

struct Fixture {
  const char* name;
  const char* domain;
  const char* problem;
  const char* makespan;   // optimal, as printed
  bool optimal_by_bound;  // the lower bound proves it
};

inline const std::vector<Fixture>& temporal_fixtures() {
  static const std::vector<Fixture> kFixtures{
      // Each needs the previous one's end: two ε-separations.
      {"chain", R"((define (domain chain) (:requirements :durative-actions)
  (:predicates (a) (b) (c))
  (:durative-action do-a :parameters () :duration (= ?duration 2) :condition () :effect (at end (a)))
  (:durative-action do-b :parameters () :duration (= ?duration 3) :condition (at start (a)) :effect (at end (b)))
  (:durative-action do-c :parameters () :duration (= ?duration 4) :condition (at start (b)) :effect (at end (c)))))",
       "(define (problem p) (:domain chain) (:init) (:goal (c)))", "9.002", true},
      {"agents", R"((define (domain agents) (:requirements :typing :durative-actions)
  (:types robot)
  (:predicates (idle ?r - robot) (done ?r - robot))
  (:durative-action work :parameters (?r - robot) :duration (= ?duration 5)
    :condition (at start (idle ?r)) :effect (and (at start (not (idle ?r))) (at end (done ?r))))))",
       "(define (problem p) (:domain agents) (:objects r1 r2 r3 - robot) (:init (idle r1) (idle r2) (idle r3))"
       " (:goal (and (done r1) (done r2) (done r3))))",
       "5.000", true},
      // Mending only fits inside the match's burning; the match must still finish.
      {"required_concurrency", R"((define (domain match) (:requirements :typing :durative-actions)
  (:types match fuse)
  (:predicates (unused ?m - match) (light) (handfree) (mended ?f - fuse))
  (:durative-action light-match :parameters (?m - match) :duration (= ?duration 8)
    :condition (at start (unused ?m))
    :effect (and (at start (not (unused ?m))) (at start (light)) (at end (not (light)))))
  (:durative-action mend :parameters (?f - fuse) :duration (= ?duration 5)
    :condition (and (at start (handfree)) (over all (light)))
    :effect (and (at start (not (handfree))) (at end (handfree)) (at end (mended ?f))))))",
       "(define (problem p) (:domain match) (:objects m - match f - fuse) (:init (unused m) (handfree))"
       " (:goal (mended f)))",
       "8.000", false},
      // One machine: the second job starts an ε after the first ends.
      {"shared_resource", R"((define (domain machine) (:requirements :typing :durative-actions)
  (:types job)
  (:predicates (free) (todo ?j - job) (done ?j - job))
  (:durative-action run :parameters (?j - job) :duration (= ?duration 3)
    :condition (and (at start (free)) (at start (todo ?j)))
    :effect (and (at start (not (free))) (at start (not (todo ?j))) (at end (free)) (at end (done ?j))))))",
       "(define (problem p) (:domain machine) (:objects j1 j2 - job) (:init (free) (todo j1) (todo j2))"
       " (:goal (and (done j1) (done j2))))",
       "6.001", true},  // the one-machine bound: both goals are added only by holders of (free)
      // Closing the door while painting would break paint's invariant: the door may only shut
      // (at close's end) an ε after painting ends.
      {"invariant", R"((define (domain invariant) (:requirements :durative-actions)
  (:predicates (door-open) (painted) (closed-once))
  (:durative-action paint :parameters () :duration (= ?duration 4)
    :condition (over all (door-open)) :effect (at end (painted)))
  (:durative-action close :parameters () :duration (= ?duration 1)
    :condition (at start (door-open)) :effect (and (at end (not (door-open))) (at end (closed-once))))))",
       "(define (problem p) (:domain invariant) (:init (door-open)) (:goal (and (painted) (closed-once))))", "4.001",
       false},
      // A switch thrown on, off and on again: turn-on happens twice. Each job runs while the
      // switch holds still, an ε after it was thrown.
      {"toggle", R"((define (domain toggle) (:requirements :durative-actions)
  (:predicates (on) (off) (done1) (done2) (done3))
  (:durative-action turn-on :parameters () :duration (= ?duration 1)
    :condition (at start (off)) :effect (and (at start (not (off))) (at end (on))))
  (:durative-action turn-off :parameters () :duration (= ?duration 1)
    :condition (at start (on)) :effect (and (at start (not (on))) (at end (off))))
  (:durative-action job1 :parameters () :duration (= ?duration 1) :condition (over all (on)) :effect (at end (done1)))
  (:durative-action job2 :parameters () :duration (= ?duration 1)
    :condition (and (at start (done1)) (over all (off))) :effect (at end (done2)))
  (:durative-action job3 :parameters () :duration (= ?duration 1)
    :condition (and (at start (done2)) (over all (on))) :effect (at end (done3)))))",
       "(define (problem p) (:domain toggle) (:init (off)) (:goal (done3)))", "6.005", false},
      // A duration between bounds: the shortest that lets the waiting job in.
      {"duration_bounds", R"((define (domain flexible) (:requirements :durative-actions :duration-inequalities)
  (:predicates (ready) (done))
  (:durative-action prepare :parameters () :duration (and (>= ?duration 2) (<= ?duration 7))
    :condition () :effect (at end (ready)))
  (:durative-action finish :parameters () :duration (= ?duration 1) :condition (at start (ready)) :effect (at end (done)))))",
       "(define (problem p) (:domain flexible) (:init) (:goal (done)))", "3.001", true},
  };
  return kFixtures;
}


// One fixture by name (throws std::out_of_range for another).
inline const Fixture& temporal_fixture(const std::string& name) {
  for (const Fixture& f : temporal_fixtures()) {
    if (name == f.name) return f;
  }
  throw std::out_of_range("no temporal fixture " + name);
}

}  // namespace dartplan::testing
