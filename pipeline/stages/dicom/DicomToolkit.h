#pragma once

namespace hes::pipeline::dicom {

// Prepares DCMTK once per process: registers the JPEG, JPEG-LS and RLE decoders so compressed
// series decode, and quiets DCMTK's own log (its messages go nowhere a user reads; ours carry
// the file and the reason instead). Safe to call from any thread, any number of times.
void initDicomToolkit();

}  // namespace hes::pipeline::dicom
