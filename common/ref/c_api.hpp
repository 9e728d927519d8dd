// What stands behind the opaque handles of gt_ref.h, for the harness (C++ only).
#pragma once

#include "../gt_ref.h"
#include "expectation.hpp"

#include <exception>
#include <memory>
#include <string>

struct gt_ref_texture {
    std::shared_ptr<const gt::ref::Texture> texture;
    // Why a call that was to change the texture (gt_ref_texture_set_level) could not: the
    // handle no longer holds what the demo uploaded, so its every use reports this.
    std::string error;
};

// C callers cannot catch exceptions, so the C API records the first error here and the
// harness reports it after reference() returns.
struct gt_expect {
    gt::ref::Expectation impl;
    std::string error;
    std::string renderer; // "llvmpipe" or "softpipe": whose glGenerateMipmap to reproduce
};

namespace gt::ref {
// Keeps why the last texture constructor of this thread returned NULL, for the error the
// first use of that NULL reports.
void record_texture_error(const std::string &what);
// Throws "reference: texture could not be made: " and that reason.
[[noreturn]] void throw_missing_texture();
// The texture behind a handle, or the throw of why there is none: NULL (the constructor's
// reason) or a failed change (the handle's error).
const std::shared_ptr<const Texture> &texture_of(const gt_ref_texture *texture);
Sampler to_sampler(const gt_ref_sampler &s);

// Runs f, keeping the first error it throws in expect->error.
template <class F> void record_errors(gt_expect *expect, F &&f) {
    try {
        f();
    } catch (const std::exception &e) {
        if (expect->error.empty()) expect->error = e.what();
    }
}
} // namespace gt::ref
