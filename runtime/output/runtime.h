// The runtime half of the pipeline: it starts from the animation table.
#pragma once
namespace ctl::runtime {
const char* rendererVersion();
}
