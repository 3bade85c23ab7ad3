// The ε-Nash gap's file (nash_file.hpp).
#include "mfswarm/io/nash_file.hpp"

#include "mfswarm/io/atomic.hpp"

namespace mfswarm::io {

void write_nash_file(const h5::Group& f, const NashTable& t, const Provenance& prov) {
  const hsize_t ns = t.sizes.size(), nq = t.quantities.size();
  const hsize_t reps = ns * nq == 0 ? 0 : t.rows.size() / (ns * nq);
  if (reps * ns * nq != t.rows.size())
    throw h5::WriteError("nash: " + std::to_string(t.rows.size()) + " row values for " +
                         std::to_string(ns) + " sizes and " + std::to_string(nq) + " quantities");
  write_provenance(f, "nash", prov);
  for (const auto& [name, value] : t.attributes) f.set_double(name, value);
  std::string requested;
  for (std::int64_t n : t.requested) {
    if (!requested.empty()) requested += ',';
    requested += std::to_string(n);
  }
  f.set_string("sizes_requested", requested);
  f.set_int("complete", t.requested == t.sizes ? 1 : 0);
  const std::vector<hsize_t> shape{ns};
  const h5::Dataset size = f.write("size", shape, t.sizes, {"1", "swarm size N", 0});
  size.make_scale("size");
  std::vector<h5::Dataset> per_size;
  for (const SizeCount& c : t.counts)
    per_size.push_back(f.write(c.name, shape, c.values, {"1", c.description, 0}));
  for (const CellColumn& c : t.columns)
    per_size.push_back(f.write(c.name, shape, c.values, {c.units, c.description, 0}));
  for (const h5::Dataset& d : per_size) d.attach_scale(size, 0);
  std::vector<std::int64_t> index(reps);
  for (hsize_t i = 0; i < reps; ++i) index[i] = static_cast<std::int64_t>(i);
  const h5::Dataset rep =
      f.write("replication", {reps}, index, {"1", "replication (its random stream)", 0});
  rep.make_scale("replication");
  const h5::Dataset q =
      f.write_strings("quantity", t.quantities, {"none", "what each row column holds", 0});
  q.make_scale("quantity");
  const h5::Dataset rows =
      f.write("rows", {ns, reps, nq}, t.rows, {t.rows_units, t.rows_description, 0});
  rows.attach_scale(size, 0);
  rows.attach_scale(rep, 1);
  rows.attach_scale(q, 2);
}

void save_nash_file(const std::string& path, const NashTable& t, const Provenance& prov) {
  write_file_atomically(path, [&](h5::File& f) { write_nash_file(f, t, prov); });
}

}  // namespace mfswarm::io
