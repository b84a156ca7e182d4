#pragma once
// The engine's neighbour-list machinery (included by engine.hpp; used only when E::lists).
//
// A disk's shell is the square of half-side s around its anchor; its "crossing" is the exit from
// that square (straight in x, a parabola-line root in z, the same exact root as a row exit). At
// the exit the disk is re-anchored where it is, leaves its old partners' lists, joins the lists
// of the disks it could now touch (found through the anchor grid: cells of d + 2s) and searches
// only those new to it: the others were searched already, by it or by them, on trajectories that
// have not changed since (a change of trajectory re-predicts over the whole list).

namespace vgas::particles {

template <class E>
void Engine<E>::predict_shell_exit(int i, const Here& h) {
  const Disk& a = disk_[i];
  const Anchor& an = anchor_[i];
  Plan& p = plan_[i];
  const double s = lists_.shell();
  double tx = inf;
  if (a.vx > 0) tx = std::max((an.x + s - h.x) / a.vx, 0.0);
  else if (a.vx < 0) tx = std::max((an.x - s - h.x) / a.vx, 0.0);
  int dir = 0;
  const double tz = flight_.row_exit(h.z, h.vz, an.z - s, an.z + s, dir);
  p.t_cross = now_ + std::min(tx, tz);
  p.cross = cross_shell;
  // Bound the piston search, as with cells: a disk that can meet the piston is re-examined every period.
  if (an.near_piston && piston().moves && p.t_cross > now_ + period_) {
    p.t_cross = now_ + period_;
    p.cross = cross_recheck;
  }
}

template <class E>
void Engine<E>::search_list(int i, const Here& h, bool only_new) {
  const Disk& a = disk_[i];
  for (const std::int32_t* it = lists_.begin(i), *e = lists_.end(i); it != e; ++it) {
    const int j = *it;
    if (only_new && mark_[j] == stamp_) continue;
    search_pair(i, a, h.x, h.z, h.vz, j, 0.0);
  }
}

template <class E>
void Engine<E>::place_anchor(int i, const Here& h) {
  const double s = lists_.shell();
  Disk& a = disk_[i];
  anchor_[i] = Anchor{h.x, h.z, h.z - s - radius_ <= piston().half_stroke + 1e-9 * d_, h.z + s + radius_ >= lid().height - 1e-9 * d_};
  a.column = grid_.column_of(h.x);
  a.row = grid_.row_of(h.z);
  grid_.insert(i, grid_.cell(a.column, a.row));
}

// Adds to i's list every disk whose anchor could touch i's (and i to theirs if both_ways).
template <class E>
void Engine<E>::gather(int i, bool both_ways) {
  const Disk& a = disk_[i];
  const Anchor& an = anchor_[i];
  const int nc = grid_.columns();
  const int row_lo = std::max(a.row - 1, 0), row_hi = std::min(a.row + 1, grid_.rows() - 1);
  for (int c = a.column - 1; c <= a.column + 1; ++c) {
    const int cc = (c + nc) % nc;
    for (int r = row_lo; r <= row_hi; ++r)
      for (int j = grid_.first(grid_.cell(cc, r)); j >= 0; j = grid_.next(j)) {
        if (j == i) continue;
        double dx = an.x - anchor_[j].x;
        if (dx > half_L_) dx -= L_;
        else if (dx < -half_L_) dx += L_;
        if (!lists_.could_touch(dx, an.z - anchor_[j].z)) continue;
        lists_.add(i, j);
        if (both_ways) lists_.add(j, i);
      }
  }
}

template <class E>
void Engine<E>::rebuild(int i) {
  Disk& a = disk_[i];
  Plan& p = plan_[i];
  const bool left_shell = p.cross != cross_recheck;
  if (left_shell) {
    ++counts_.crossing;
    // Anchors live in [0, L): wrap the disk as a cell crossing does (x shifted, t untouched).
    const double x = x_at(a, now_);
    if (x >= L_) a.x -= L_;
    else if (x < 0) a.x += L_;
    const Here h = here(a);
    ++stamp_;
    for (const std::int32_t* it = lists_.begin(i), *e = lists_.end(i); it != e; ++it) {
      mark_[*it] = stamp_;
      lists_.remove(*it, i);
    }
    lists_.clear(i);
    grid_.remove(i);
    place_anchor(i, h);
    gather(i, true);
  } else {
    ++counts_.recheck;
  }
  if (ends_at_crossing(p.hit)) p.t_hit = inf, p.hit = hit_none;  // as after a cell crossing
  const Here h = here(a);
  predict_shell_exit(i, h);
  predict_walls(i, h);
  if (left_shell) search_list(i, h, true);
  schedule(i);
}

}  // namespace vgas::particles
