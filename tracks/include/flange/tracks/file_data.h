// The tracks' results as the file formats hold them: a built track as a
// track file's data (formats/track_file.h: the sampled centre line, cant,
// widening, grade, friction, kinks, the curves' table and the sections'
// summary) and irregularity channels as an irregularity file's
// (formats/irregularity_file.h). The command, the tests and the benchmarks
// write through these.
#pragma once
#include "flange/formats/irregularity_file.h"
#include "flange/formats/track_file.h"
#include "flange/tracks/geometry.h"
#include "flange/tracks/irregularity.h"

namespace flange::tracks {

// created_by is left empty (the writer of the file says who made it)
TrackFileData ToTrackFile(const TrackGeometry& g);
IrregularityFileData ToIrregularityFile(const IrregularityChannels& c);

}  // namespace flange::tracks
