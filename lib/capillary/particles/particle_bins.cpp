#include "capillary/particles/particle_bins.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <numeric>

namespace capillary {

ParticleBins ParticleBins::build(const GridGeometry& g, Particles& particles) {
    const size_t n = particles.size();
    std::vector<std::pair<int64_t, size_t>> keyed(n);
    tbb::parallel_for(size_t(0), n, [&](size_t i) {
        keyed[i] = {g.cellKey(g.cellOf(openvdb::Vec3d(particles.position[i]))), i};
    });
    // (key, original index) pairs are unique, so the sorted order is unique too.
    tbb::parallel_sort(keyed.begin(), keyed.end());
    std::vector<size_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = keyed[i].second;
    particles.permute(order);

    auto begin = openvdb::Int32Grid::create(/*background=*/0);
    auto count = openvdb::Int32Grid::create(/*background=*/0);
    begin->setTransform(g.transform());
    count->setTransform(g.transform());
    auto bAcc = begin->getAccessor();
    auto cAcc = count->getAccessor();
    for (size_t i = 0; i < n;) {
        size_t j = i;
        while (j < n && keyed[j].first == keyed[i].first) ++j;
        const openvdb::Coord c = g.cellOf(openvdb::Vec3d(particles.position[i]));
        bAcc.setValue(c, int(i));
        cAcc.setValue(c, int(j - i));
        i = j;
    }
    return ParticleBins(begin, count);
}

}  // namespace capillary
