// Appendix A files in a script, so that old models load into the same
// representation as models written in the language (§2.4: "compatible with any
// type of modelling system"). `model NAME from "file"` takes a file's primitives,
// displays and materials; a set's `lights from "file"` takes its lighting model
// (lights, background, fog). What no statement takes is a warning.
#pragma once

#include <string>

#include "compiler/sema/appendix_a.h"
#include "compiler/sema/forms.h"

namespace ctl {

// One Appendix A file a script names; the loader (compiler/check) reads each once.
struct ModelFileUse {
  std::string named;  // as the script first names it
  std::string path;   // where it was found
  ModelFile contents;
  bool readOk = false;       // read without errors
  SourceRange firstNamed;    // where the script first names it
  bool lightsTaken = false;  // a set's `lights from` took its lighting model
};

// `model NAME from "file"` (`at`: the file name): the file's primitives and
// displays become `model`'s, and its materials join the script's. A material of
// the same name as one already defined is the same material when every field is
// equal (another pose's file, the script's own library), else an error.
void importModel(decl::Model& model, ModelFileUse& use, const SourceRange& at, FormContext& ctx);

// A set's `lights from "file"`: the file's lights join the set's; its BCOLOR and FOG
// become the set's background and fog unless the set gives its own.
void importLights(decl::SetDef& set, ModelFileUse& use, const SourceRange& at, bool ownBackground,
                  bool ownFog, FormContext& ctx);

// A script's `material` after a model file gave one of the same name: true when
// that settles it (the same material: nothing to add; a different one: reported).
bool meetsImportedMaterial(const decl::Material& m, FormContext& ctx);

// After every statement: a warning for a file's lighting model that no set took and
// for its camera fields, which nothing uses (cameras are the script's).
void warnUnused(const ModelFileUse& use, Diagnostics& diags);

}  // namespace ctl
