// Keyed parameters (§3.5): `PARAM V [-> V] [interpolation] frames A..B`, the
// heading modes and staggers, shared by cameras, cast members and lights.
#pragma once

#include <functional>
#include <optional>

#include "compiler/sema/forms/form.h"

namespace ctl::forms {

std::optional<decl::Interp> interpWord(Args& a);

// `frames A..B` or `frame N` — required on every keyed statement.
bool keyFrames(Args& a, decl::Key& k);

using ReadFn = std::function<std::optional<double>(Args&)>;
ReadFn angleIn(const char* what, double lo, double hi);
ReadFn anyAngle(const char* what);
ReadFn numberIn(const char* what, double lo, double hi);

// PARAM V [-> V] [interpolation] frames A..B | frame N   (keyed), or PARAM V (initial value).
// Reports a malformed statement with its form's usage.
void scalarParam(Args& a, decl::Object& obj, decl::Param p, const ReadFn& read,
                 decl::Interp defaultInterp, double* initial);

// The forms every kind of object shares.
Form atForm(decl::Object& obj);
Form heightForm(decl::Object& obj);
Form tiltForm(decl::Object& obj);
Form headingForm(decl::Object& obj);
// A camera staggers its view point (`stagger [view] …`); others their body.
Form staggerForm(decl::Object& obj, bool camera);

}  // namespace ctl::forms
