#include "dem/halo_plan.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "core/error.hpp"

namespace gs::dem {

void plan_halo(HaloPlan& out, const ContactCandidates& c,
               const std::vector<std::size_t>& block_groups, const JSideLayout& j,
               std::size_t i_records, std::size_t n, std::size_t block) {
  const CandidateLanes& l = c.lanes;
  const std::size_t candidates = c.size();
  const std::size_t runs = j.split.size() - 1, blocks = j.split.back();
  GS_ASSERT(block_groups.size() == blocks + 1, "plan_halo: one group range per block");
  // The run of every bead, looked up per candidate below (a division per lookup costs more).
  std::vector<int> bead_run(n);
  for (std::size_t r = 0; r < runs; ++r)
    std::fill(bead_run.begin() + std::min(n, j.split[r] * block),
              bead_run.begin() + std::min(n, j.split[r + 1] * block), int(r));
  const auto run_of_bead = [&](Index k) { return std::size_t(bead_run[std::size_t(k)]); };
  const auto first_bead = [&](std::size_t r) { return Index(std::min(n, j.split[r] * block)); };

  out.runs.resize(runs);
  out.scratch_first = j.records;
  out.records = j.records + runs * HaloPlan::kScratchRecords;
  const auto scratch = [&](std::size_t r, std::size_t t) {
    return Index(out.scratch_first + r * HaloPlan::kScratchRecords + t % CandidateLanes::kLanes);
  };
  out.kernel_i.assign(l.i.begin(), l.i.end());
  out.kernel_j.assign(l.j.begin(), l.j.end());
  out.kernel_j_record.assign(j.record.begin(), j.record.end());

  // The candidates whose kernel run is not the run of both beads (with that run), the halo
  // entries per run, and the beads read by a run other than their own.
  std::vector<std::pair<std::size_t, std::size_t>> crossing;  // (slot, evaluating run)
  std::vector<std::vector<std::size_t>> entries(runs);
  std::vector<std::uint8_t> read_elsewhere(n, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t r = std::size_t(j.run_of[b]);
    for (std::size_t t = block_groups[b]; t < block_groups[b + 1]; ++t) {
      if (t >= candidates) {
        // The inert padding, on a bead of the run itself rather than on bead 0.
        out.kernel_i[t] = out.kernel_j[t] = first_bead(r);
        continue;
      }
      const Index i = l.i[t], k = l.j[t];
      const std::size_t ri = run_of_bead(i), rk = run_of_bead(k);
      if (ri == r && rk == r) continue;
      crossing.emplace_back(t, r);
      if (ri != r) {
        entries[ri].push_back(t);
        read_elsewhere[std::size_t(i)] = 1;
      }
      if (rk != r) {
        if (rk != ri) entries[rk].push_back(t);
        read_elsewhere[std::size_t(k)] = 1;
        out.kernel_j_record[t] = scratch(r, t);
      }
    }
  }
  // A halo entry reads the beads of other runs than the halo's too.
  for (std::size_t h = 0; h < runs; ++h)
    for (const std::size_t t : entries[h])
      for (const Index k : {l.i[t], l.j[t]})
        if (run_of_bead(k) != h) read_elsewhere[std::size_t(k)] = 1;

  // Ghost records in bead order, so each run's exported beads are one range of them.
  std::vector<Index> ghost_of(n, -1);
  std::size_t ghosts = 0;
  for (std::size_t r = 0; r < runs; ++r) {
    RunHalo& h = out.runs[r];
    h.exported.clear();
    h.ghost_first = ghosts;
    for (Index k = first_bead(r); k < first_bead(r + 1); ++k)
      if (read_elsewhere[std::size_t(k)]) {
        ghost_of[std::size_t(k)] = Index(n + ghosts++);
        h.exported.push_back(k);
      }
  }
  out.ghosts = ghosts;
  std::vector<std::vector<std::uint8_t>> reads(runs, std::vector<std::uint8_t>(runs, 0));
  const auto as_read_by = [&](std::size_t r, Index k) {
    const std::size_t owner = run_of_bead(k);
    if (owner == r) return k;
    reads[r][owner] = 1;
    return ghost_of[std::size_t(k)];
  };
  for (std::size_t r = 0; r < runs; ++r) out.runs[r].first_ghost_reader = j.split[r + 1];
  for (const auto& [t, r] : crossing) {
    out.kernel_i[t] = as_read_by(r, l.i[t]);
    out.kernel_j[t] = as_read_by(r, l.j[t]);
    // Slots increase with the block, so a run's first crossing candidate is in its first reader.
    std::size_t& first = out.runs[r].first_ghost_reader;
    if (first == j.split[r + 1])
      first = std::size_t(std::upper_bound(block_groups.begin(), block_groups.end(), t) -
                          block_groups.begin()) -
              1;
  }

  out.evaluated_twice = 0;
  out.i_records = i_records;
  for (std::size_t r = 0; r < runs; ++r) {
    RunHalo& h = out.runs[r];
    const std::vector<std::size_t>& e = entries[r];
    std::vector<std::size_t> sorted = e;
    std::sort(sorted.begin(), sorted.end());
    out.evaluated_twice += sorted.size();
    CandidateLanes& lanes = h.lanes;
    lanes.assign_zero(sorted.size());
    lanes.box_x = l.box_x;
    lanes.box_z = l.box_z;
    lanes.pair_table = l.pair_table;
    lanes.coded = l.coded;
    const std::size_t halo_padded = lanes.padded_size();
    // A lane group of records between two runs' halos, so that they never share a line.
    h.i_side_first = out.i_records;
    out.i_records += halo_padded + CandidateLanes::kLanes;
    lanes.j_slot.assign(halo_padded, 0);
    h.slot.assign(sorted.begin(), sorted.end());
    bool straddle_found = false;
    h.straddle_slot = h.straddle_entry = 0;
    for (std::size_t q = 0; q < halo_padded; ++q) {
      if (q >= sorted.size()) {
        lanes.i[q] = lanes.j[q] = first_bead(r);
        lanes.j_slot[q] = scratch(r, q);
        continue;
      }
      const std::size_t t = sorted[q];
      lanes.i[q] = as_read_by(r, l.i[t]);
      lanes.j[q] = as_read_by(r, l.j[t]);
      lanes.j_slot[q] = run_of_bead(l.j[t]) == r ? j.record[t] : scratch(r, t);
      lanes.image_x[q] = l.image_x[t];
      lanes.image_z[q] = l.image_z[t];
      lanes.radius_sum[q] = l.radius_sum[t];
      lanes.normal[q] = l.normal[t];
      lanes.damping[q] = l.damping[t];
      lanes.rolling_lever[q] = l.rolling_lever[t];
      lanes.pair_code[q] = l.pair_code[t];
      lanes.xi_x[q] = l.xi_x[t];
      lanes.xi_y[q] = l.xi_y[t];
      lanes.xi_z[q] = l.xi_z[t];
      lanes.status[q] = l.status[t];
      if (run_of_bead(l.i[t]) == r) {
        // The entries with i in this run are one range of slots (those of the beads from the
        // run's first on that lie in a lower block's lane group), hence of entries.
        if (!straddle_found) {
          h.straddle_slot = Index(t);
          h.straddle_entry = Index(q);
          straddle_found = true;
        }
        GS_ASSERT(Index(t) - h.straddle_slot == Index(q) - h.straddle_entry,
                  "plan_halo: the i sides of a run's beads from other kernels must be one range");
      }
    }
    h.reads_from.clear();
    for (std::size_t s = 0; s < runs; ++s)
      if (reads[r][s]) h.reads_from.push_back(int(s));
  }
}

void refresh_halo_history(HaloPlan& plan, const CandidateLanes& l) {
  for (RunHalo& h : plan.runs)
    for (std::size_t q = 0; q < h.slot.size(); ++q) {
      const std::size_t t = std::size_t(h.slot[q]);
      h.lanes.xi_x[q] = l.xi_x[t];
      h.lanes.xi_y[q] = l.xi_y[t];
      h.lanes.xi_z[q] = l.xi_z[t];
      h.lanes.status[q] = l.status[t];
    }
}

}  // namespace gs::dem
