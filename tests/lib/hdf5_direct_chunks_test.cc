// The direct chunk reader against the HDF5 library itself: the checksums its
// Fletcher-32 filter wrote, and the values H5Dread gives, for every layout the
// reader takes, a partial last chunk, and chunks the reader must leave to the
// library (a damaged one, a compressed dataset).
#include "lib/hdf5_direct_chunks.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "lib/recording.h"
#include "lib/sample_buffer.h"
#include "lib/temporary_folder.h"

namespace sn {
namespace {

namespace fs = std::filesystem;

struct Written {
  std::string path;
  std::vector<double> values;  // row-major (rows, columns)
};

// A chunked dataset /gyro written by the HDF5 library with its own filters.
Written Write(const fs::path& folder, const std::string& name, hsize_t rows, hsize_t columns, hsize_t chunk_rows,
              bool fletcher, bool deflate, const std::vector<double>& values, hsize_t userblock = 0) {
  Written w{(folder / name).string(), values};
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  if (userblock > 0) H5Pset_userblock(fcpl, userblock);
  const hid_t file = H5Fcreate(w.path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  const int rank = columns == 1 ? 1 : 2;
  const hsize_t dims[2] = {rows, columns}, chunk[2] = {chunk_rows, columns};
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, rank, chunk);
  if (deflate) H5Pset_deflate(dcpl, 1);
  if (fletcher) H5Pset_fletcher32(dcpl);
  const hid_t ds = H5Dcreate2(file, "/gyro", H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  const hid_t attr_space = H5Screate(H5S_SCALAR);
  const double rate = 100.0;
  const hid_t attr = H5Acreate2(ds, "sample_rate_hz", H5T_NATIVE_DOUBLE, attr_space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, H5T_NATIVE_DOUBLE, &rate);
  H5Aclose(attr);
  const hid_t str = H5Tcopy(H5T_C_S1);
  H5Tset_size(str, 5);
  const hid_t units = H5Acreate2(ds, "units", str, attr_space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(units, str, "rad/s");
  H5Aclose(units);
  H5Tclose(str);
  H5Sclose(attr_space);
  H5Dclose(ds);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(file);
  return w;
}

std::vector<double> Gaussian(std::size_t n, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1e-3);
  std::vector<double> v(n);
  for (double& x : v) x = normal(rng);
  return v;
}

class DirectChunks : public ::testing::Test {
 protected:
  void SetUp() override {
    auto folder = TemporaryFolder::Create(::testing::TempDir(), "sn-direct-chunks");
    ASSERT_TRUE(folder) << folder.error().message;
    folder_.emplace(std::move(*folder));
  }
  fs::path Folder() const { return folder_->path(); }
  std::optional<TemporaryFolder> folder_;
};

TEST_F(DirectChunks, Fletcher32IsTheChecksumTheLibrarysFilterStored) {
  // Values whose 16-bit words hit the folding's corners: all zero (sums 0),
  // all 0xff (every word 65535, sums that are multiples of 65535), single
  // words, and Gaussian doubles; chunk sizes from 1 row to 100000 rows.
  std::vector<std::vector<double>> cases;
  cases.push_back(std::vector<double>(4096, 0.0));
  std::vector<double> ones(4096);
  std::memset(ones.data(), 0xff, ones.size() * sizeof(double));
  cases.push_back(ones);
  std::vector<double> one_word(4096, 0.0);
  std::memset(reinterpret_cast<unsigned char*>(one_word.data()) + 4000, 0x01, 1);
  cases.push_back(one_word);
  cases.push_back(Gaussian(250000, 7));
  int checked = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    for (const hsize_t chunk_rows : {hsize_t{1}, hsize_t{3}, hsize_t{1000}, hsize_t{100000}}) {
      const hsize_t rows = cases[c].size();
      if (chunk_rows > rows || (chunk_rows < 1000 && rows > 4096)) continue;
      const Written w = Write(Folder(), "f.h5", rows, 1, chunk_rows, true, false, cases[c]);
      const hid_t file = H5Fopen(w.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      const hid_t ds = H5Dopen2(file, "/gyro", H5P_DEFAULT);
      std::vector<unsigned char> raw(chunk_rows * sizeof(double) + 4);
      for (hsize_t row = 0; row < rows && row < 20 * chunk_rows; row += chunk_rows) {
        const hsize_t offset[1] = {row};
        hsize_t size = 0;
        ASSERT_GE(H5Dget_chunk_storage_size(ds, offset, &size), 0);
        ASSERT_EQ(size, raw.size());
        std::uint32_t mask = 0;
        ASSERT_GE(H5Dread_chunk(ds, H5P_DEFAULT, offset, &mask, raw.data()), 0);
        std::uint32_t stored = 0;
        std::memcpy(&stored, raw.data() + raw.size() - 4, 4);
        EXPECT_EQ(hdf5::Fletcher32(raw.data(), raw.size() - 4), stored) << "case " << c << " chunk rows " << chunk_rows;
        ++checked;
      }
      H5Dclose(ds);
      H5Fclose(file);
    }
  }
  EXPECT_GT(checked, 100);
}

// The values ReadChannel gives, for the axis, equal the written ones bit for bit.
void ExpectReadsAsWritten(const Written& w, hsize_t columns) {
  auto recording = InspectRecording(w.path);
  ASSERT_TRUE(recording) << recording.error().message;
  const hsize_t rows = w.values.size() / columns;
  for (hsize_t axis = 0; axis < columns; ++axis) {
    SampleBuffer out;
    auto scan = ReadChannel(*recording, recording->signals[0], static_cast<int>(axis), out);
    ASSERT_TRUE(scan) << scan.error().message;
    ASSERT_EQ(out.size(), rows);
    for (hsize_t r = 0; r < rows; ++r)
      ASSERT_EQ(std::memcmp(&out[r], &w.values[r * columns + axis], sizeof(double)), 0) << "row " << r;
  }
}

TEST_F(DirectChunks, EveryLayoutItTakesReadsAsTheLibraryWroteIt) {
  // Rank 1 and rows x 3, whole and partial last chunks, with and without the
  // checksum; the layouts it leaves to H5Dread (no checksum, deflate) read
  // the same.
  // A user block (HDF5 addresses then start after it) reads the same.
  for (const hsize_t columns : {hsize_t{1}, hsize_t{3}})
    for (const hsize_t rows : {hsize_t{65536}, hsize_t{65536 + 17}, hsize_t{5}})
      for (const bool fletcher : {true, false})
        for (const bool deflate : {false, true})
          for (const hsize_t userblock : {hsize_t{0}, hsize_t{1024}}) {
            const Written w = Write(Folder(), "r.h5", rows, columns, std::min<hsize_t>(rows, 4096), fletcher, deflate,
                                    Gaussian(rows * columns, static_cast<std::uint32_t>(rows + columns)), userblock);
            SCOPED_TRACE("columns " + std::to_string(columns) + " rows " + std::to_string(rows) +
                         (fletcher ? " fletcher" : "") + (deflate ? " deflate" : "") + " user block " +
                         std::to_string(userblock));
            ExpectReadsAsWritten(w, columns);
            const hid_t file = H5Fopen(w.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
            const hid_t ds = H5Dopen2(file, "/gyro", H5P_DEFAULT);
            const auto layout = hdf5::DirectChunkLayoutOf(ds);
            EXPECT_EQ(layout.has_value(), fletcher && !deflate);
            if (layout) {
              // Nothing is left to H5Dread on an undamaged file.
              std::vector<double> out(rows + 1);
              EXPECT_TRUE(hdf5::ReadColumnDirect(ds, *layout, columns - 1, 0, rows, out.data(), true).empty());
              for (hsize_t r = 0; r < rows; ++r)
                ASSERT_EQ(std::memcmp(&out[r], &w.values[r * columns + columns - 1], sizeof(double)), 0) << "row " << r;
            }
            H5Dclose(ds);
            H5Fclose(file);
          }
}

TEST_F(DirectChunks, StretchesThatCutChunksReadAllColumnsAsStored) {
  // The streamed reader asks for blocks that need not start or end on a
  // chunk: every stretch of rows, all columns interleaved, and one column.
  const hsize_t rows = 10 * 1000 + 7, columns = 3, chunk_rows = 1000;
  const Written w = Write(Folder(), "s.h5", rows, columns, chunk_rows, true, false, Gaussian(rows * columns, 11));
  const hid_t file = H5Fopen(w.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t ds = H5Dopen2(file, "/gyro", H5P_DEFAULT);
  const auto layout = hdf5::DirectChunkLayoutOf(ds);
  ASSERT_TRUE(layout);
  for (const auto& [first, count] : std::vector<std::pair<hsize_t, hsize_t>>{
           {0, rows}, {0, 1000}, {1000, 3000}, {999, 2}, {1, 998}, {4500, 5507}, {10000, 7}, {123, 4567}}) {
    SCOPED_TRACE("rows " + std::to_string(first) + " + " + std::to_string(count));
    std::vector<double> all(count * columns + 1), one(count + 1);
    EXPECT_TRUE(hdf5::ReadColumnDirect(ds, *layout, hdf5::kAllColumns, first, count, all.data(), true).empty());
    EXPECT_TRUE(hdf5::ReadColumnDirect(ds, *layout, 1, first, count, one.data(), false).empty());
    ASSERT_EQ(std::memcmp(all.data(), w.values.data() + first * columns, count * columns * sizeof(double)), 0);
    for (hsize_t r = 0; r < count; ++r)
      ASSERT_EQ(std::memcmp(&one[r], &w.values[(first + r) * columns + 1], sizeof(double)), 0) << r;
  }
  H5Dclose(ds);
  H5Fclose(file);
}

TEST_F(DirectChunks, ADamagedChunkIsLeftToTheLibraryWhichRefusesIt) {
  const std::size_t rows = 3 * 4096;
  const Written w = Write(Folder(), "d.h5", rows, 1, 4096, true, false, Gaussian(rows, 3));
  // Flip a bit of a value in the second chunk.
  std::vector<char> bytes;
  {
    std::ifstream in(w.path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  double probe = w.values[4096 + 100];
  const auto it = std::search(bytes.begin(), bytes.end(), reinterpret_cast<const char*>(&probe),
                              reinterpret_cast<const char*>(&probe) + sizeof probe);
  ASSERT_NE(it, bytes.end());
  *(it + 3) ^= 0x10;
  {
    std::ofstream out(w.path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  const hid_t file = H5Fopen(w.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t ds = H5Dopen2(file, "/gyro", H5P_DEFAULT);
  const auto layout = hdf5::DirectChunkLayoutOf(ds);
  ASSERT_TRUE(layout);
  std::vector<double> out(rows + 1);
  const auto left = hdf5::ReadColumnDirect(ds, *layout, 0, 0, rows, out.data(), true);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].first, 4096u);
  EXPECT_EQ(left[0].count, 4096u);
  H5Dclose(ds);
  H5Fclose(file);

  auto recording = InspectRecording(w.path);
  ASSERT_TRUE(recording) << recording.error().message;
  SampleBuffer samples;
  auto scan = ReadChannel(*recording, recording->signals[0], 0, samples);
  ASSERT_FALSE(scan);
  EXPECT_EQ(scan.error().code, ErrorCode::kInput);
  EXPECT_NE(scan.error().message.find("Fletcher-32 checksum mismatch"), std::string::npos) << scan.error().message;
}

}  // namespace
}  // namespace sn
