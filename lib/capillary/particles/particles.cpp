#include "capillary/particles/particles.h"

namespace capillary {

void Particles::compact(const std::vector<char>& keep) {
    size_t n = 0;
    for (size_t i = 0; i < size(); ++i) {
        if (!keep[i]) continue;
        position[n] = position[i];
        velocity[n] = velocity[i];
        affine[n] = affine[i];
        ++n;
    }
    position.resize(n);
    velocity.resize(n);
    affine.resize(n);
}

void Particles::permute(const std::vector<size_t>& order) {
    auto apply = [&](auto& v) {
        auto copy = v;
        for (size_t i = 0; i < order.size(); ++i) v[i] = copy[order[i]];
    };
    apply(position);
    apply(velocity);
    apply(affine);
}

}  // namespace capillary
