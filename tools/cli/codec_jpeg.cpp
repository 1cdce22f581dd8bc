// JPEG with libjpeg(-turbo), as OpenCV 4.6's JpegDecoder and JpegEncoder (grfmt_jpeg.cpp) call it. Decoding: a suspending
// memory source (no fake EOI), RGB swapped to BGR, no EXIF rotation (IMREAD_UNCHANGED). Its quirks are kept
// on purpose, since they are what the CLI read before: a truncated baseline file repeats its last decoded
// row, and an error in jpeg_finish_decompress still returns the image. CMYK / YCCK files are left to OpenCV.
// Encoding: quality 95, baseline, libjpeg's default 4:2:0, alpha dropped.
#include "native_codecs.hpp"

#include <cstdio>  // jpeglib.h needs FILE
#include <jpeglib.h>

#include <csetjmp>
#include <cstring>

namespace curvesmooth::cli {

namespace {

struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
};

[[noreturn]] void jump_on_error(j_common_ptr cinfo) { std::longjmp(reinterpret_cast<ErrorManager*>(cinfo->err)->jump, 1); }
void quiet_message(j_common_ptr) {}  // the warnings OpenCV printed ("Corrupt JPEG data: ...")

void do_nothing(j_decompress_ptr) {}
boolean suspend(j_decompress_ptr) { return FALSE; }  // no more data: libjpeg suspends, as with OpenCV
void skip_bytes(j_decompress_ptr cinfo, long count) {
  jpeg_source_mgr& source = *cinfo->src;
  if (count > static_cast<long>(source.bytes_in_buffer)) {
    source.next_input_byte += source.bytes_in_buffer;
    source.bytes_in_buffer = 0;
  } else {
    source.next_input_byte += count;
    source.bytes_in_buffer -= static_cast<std::size_t>(count);
  }
}

enum class Outcome { Image, Empty, LeftToOpenCV };

// JpegDecoder::readHeader then readData. No object with a destructor lives here across setjmp; `image` is
// the caller's. `result` is volatile, like OpenCV's: a longjmp after the rows keeps the image.
Outcome decode(jpeg_decompress_struct& cinfo, ErrorManager& errors, jpeg_source_mgr& source,
               const std::vector<unsigned char>& bytes, cv::Mat& image) {
  volatile Outcome result = Outcome::Empty;
  if (setjmp(errors.jump)) return result;
  jpeg_create_decompress(&cinfo);
  source.init_source = do_nothing;
  source.fill_input_buffer = suspend;
  source.skip_input_data = skip_bytes;
  source.resync_to_restart = jpeg_resync_to_restart;
  source.term_source = do_nothing;
  source.next_input_byte = bytes.data();
  source.bytes_in_buffer = bytes.size();
  cinfo.src = &source;
  jpeg_save_markers(&cinfo, JPEG_APP0 + 1, 0xffff);  // OpenCV reads EXIF; kept so libjpeg's work is the same
  jpeg_read_header(&cinfo, TRUE);
  cinfo.scale_num = 1;
  cinfo.scale_denom = 1;
  jpeg_calc_output_dimensions(&cinfo);
  const int width = static_cast<int>(cinfo.output_width), height = static_cast<int>(cinfo.output_height);
  if (cinfo.num_components == 4) return result = Outcome::LeftToOpenCV;  // CMYK: OpenCV's own conversion
  if (!size_allowed(width, height)) return result;
  const bool color = cinfo.num_components > 1;
  image.create(height, width, color ? CV_8UC3 : CV_8UC1);
  cinfo.out_color_space = color ? JCS_RGB : JCS_GRAYSCALE;
  cinfo.out_color_components = color ? 3 : 1;
  jpeg_start_decompress(&cinfo);
  JSAMPARRAY row = (*cinfo.mem->alloc_sarray)(reinterpret_cast<j_common_ptr>(&cinfo), JPOOL_IMAGE, width * 4, 1);
  for (int y = 0; y < height; ++y) {
    jpeg_read_scanlines(&cinfo, row, 1);  // as OpenCV: a suspended read leaves the previous row in place
    unsigned char* out = image.ptr(y);
    const unsigned char* in = row[0];
    if (!color) {
      std::memcpy(out, in, static_cast<std::size_t>(width));
      continue;
    }
    for (int x = 0; x < width; ++x, out += 3, in += 3) out[0] = in[2], out[1] = in[1], out[2] = in[0];
  }
  result = Outcome::Image;
  jpeg_finish_decompress(&cinfo);
  return result;
}

// A growing byte vector as libjpeg's destination, filled in chunks of 4 KB as OpenCV's.
struct Destination {
  jpeg_destination_mgr pub;
  std::vector<unsigned char>* out;
  std::vector<unsigned char> chunk;
};

void start_output(j_compress_ptr) {}
boolean flush_chunk(j_compress_ptr cinfo) {
  auto& destination = *reinterpret_cast<Destination*>(cinfo->dest);
  destination.out->insert(destination.out->end(), destination.chunk.begin(), destination.chunk.end());
  destination.pub.next_output_byte = destination.chunk.data();
  destination.pub.free_in_buffer = destination.chunk.size();
  return TRUE;
}
void finish_output(j_compress_ptr cinfo) {
  auto& destination = *reinterpret_cast<Destination*>(cinfo->dest);
  const std::size_t used = destination.chunk.size() - destination.pub.free_in_buffer;
  destination.out->insert(destination.out->end(), destination.chunk.begin(), destination.chunk.begin() + used);
}

// JpegEncoder::write with default parameters. OpenCV swaps BGR(A) rows to RGB first; libjpeg-turbo reads BGR
// and BGRA itself (JCS_EXT_*) with the same colour conversion, so the bytes are the same (tested) and no row is
// copied.
bool encode(jpeg_compress_struct& cinfo, ErrorManager& errors, const cv::Mat& image) {
  if (setjmp(errors.jump)) return false;
  const int channels = image.channels();
  cinfo.image_width = static_cast<JDIMENSION>(image.cols);
  cinfo.image_height = static_cast<JDIMENSION>(image.rows);
  cinfo.input_components = channels > 1 ? 3 : 1;
  cinfo.in_color_space = channels > 1 ? JCS_RGB : JCS_GRAYSCALE;
  jpeg_set_defaults(&cinfo);  // with JCS_RGB, as OpenCV: the defaults then are those of RGB
  cinfo.restart_interval = 0;
  jpeg_set_quality(&cinfo, 95, TRUE);
  if (channels > 1) {
    cinfo.input_components = channels;
    cinfo.in_color_space = channels == 3 ? JCS_EXT_BGR : JCS_EXT_BGRX;  // alpha dropped, as OpenCV does
  }
  jpeg_start_compress(&cinfo, TRUE);
  for (int y = 0; y < image.rows; ++y) {
    JSAMPROW row = const_cast<JSAMPROW>(image.ptr(y));
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  return true;
}

}  // namespace

bool encode_jpeg(const cv::Mat& image, std::vector<unsigned char>& bytes) {
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) return false;
  jpeg_compress_struct cinfo{};
  ErrorManager errors{};
  cinfo.err = jpeg_std_error(&errors.pub);
  errors.pub.error_exit = jump_on_error;
  errors.pub.output_message = quiet_message;
  jpeg_create_compress(&cinfo);
  bytes.clear();
  Destination destination{};
  destination.out = &bytes;
  destination.chunk.resize(1 << 12);
  destination.pub.init_destination = start_output;
  destination.pub.empty_output_buffer = flush_chunk;
  destination.pub.term_destination = finish_output;
  destination.pub.next_output_byte = destination.chunk.data();
  destination.pub.free_in_buffer = destination.chunk.size();
  cinfo.dest = &destination.pub;
  const bool ok = encode(cinfo, errors, image);
  jpeg_destroy_compress(&cinfo);
  if (!ok) bytes.clear();
  return ok;
}

std::optional<cv::Mat> decode_jpeg(const std::vector<unsigned char>& bytes) {
  jpeg_decompress_struct cinfo{};
  ErrorManager errors{};
  cinfo.err = jpeg_std_error(&errors.pub);
  errors.pub.error_exit = jump_on_error;
  errors.pub.output_message = quiet_message;
  jpeg_source_mgr source{};
  cv::Mat image;
  const Outcome outcome = decode(cinfo, errors, source, bytes, image);
  jpeg_destroy_decompress(&cinfo);
  if (outcome == Outcome::LeftToOpenCV) return std::nullopt;
  if (outcome == Outcome::Empty) image.release();
  return image;
}

}  // namespace curvesmooth::cli
