// Chunks compressed ahead (output/chunk_pack.hpp) are the bytes HDF5's shuffle and deflate
// filters make: a run written from packed chunks (H5Dwrite_chunk) equals the same run written
// from its values (H5Dwrite), value by value and chunk by chunk as stored.
#include "output/chunk_pack.hpp"
#include "output/h5_file.hpp"

#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "tests/test_tmp.hpp"

using namespace snake::out;

namespace {

RunData sample_run() {
    RunData run;
    run.id = "000003";
    run.attrs["k"] = 2.0;
    Array t{"t", {}, 5000, 1, false, "s", "time", {}};
    for (int i = 0; i < 5000; ++i) t.data.push_back(0.01 * i);
    // 10 columns of float32: 1638 rows per chunk, the last of three chunks part-filled
    Array omega{"omega", {}, 3500, 10, true, "rad/s", "", {}};
    for (int i = 0; i < 3500 * 10; ++i) omega.data.push_back(30 * std::sin(0.001 * i) + 1e-3 * (i % 7));
    omega.data[17] = std::numeric_limits<double>::quiet_NaN();
    omega.data[18] = -0.0;
    omega.data[19] = 1e-40;  // a float32 subnormal
    Array one{"one_row", {1.5, -2.5, 3.25}, 1, 3, false, "", "", {"a", "b", "c"}};
    Array empty{"joint_yaw", {}, 5000, 0, true, "rad", "", {}};
    run.arrays = {t, omega, one, empty};
    return run;
}

/// Every chunk of dataset `path` as stored (raw bytes after the filters) and its filter mask.
std::vector<std::vector<unsigned char>> raw_chunks(const std::string& file, const std::string& path,
                                                   std::vector<std::uint32_t>& masks) {
    std::vector<std::vector<unsigned char>> out;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t ds = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(ds);
    hsize_t n = 0;
    H5Dget_num_chunks(ds, space, &n);
    for (hsize_t i = 0; i < n; ++i) {
        hsize_t offset[2] = {0, 0}, size = 0;
        unsigned mask = 0;
        haddr_t addr = 0;
        H5Dget_chunk_info(ds, space, i, offset, &mask, &addr, &size);
        std::vector<unsigned char> bytes(size);
        std::uint32_t filters = 0;
        H5Dread_chunk(ds, H5P_DEFAULT, offset, &filters, bytes.data());
        masks.push_back(filters);
        out.push_back(std::move(bytes));
    }
    H5Sclose(space);
    H5Dclose(ds);
    H5Fclose(f);
    return out;
}

}  // namespace

TEST_CASE("chunks packed ahead are what HDF5's filters store", "[output]") {
    const std::vector<Column> columns = {{"run_id", Column::Type::i64, "", "the run"}};
    const std::string plain = snake_test::tmp("chunks_plain.h5"), packed = snake_test::tmp("chunks_packed.h5");
    RunData run = sample_run();
    H5File::create(plain, {}, columns).write_run(run);
    pack_arrays(run);
    CHECK(run.arrays[0].packed.size() == 1);  // 5000 rows of 1 column: one chunk
    CHECK(run.arrays[1].packed.size() == 3);  // ceil(3500 / 1638)
    CHECK(run.arrays[2].packed.size() == 1);
    CHECK(run.arrays[3].packed.empty());      // no values, no chunks
    H5File::create(packed, {}, columns).write_run(run);

    const H5File a = H5File::open(plain, false), b = H5File::open(packed, false);
    for (const Array& arr : run.arrays) {
        INFO(arr.name);
        const std::string path = "runs/" + run.id + "/" + arr.name;
        const auto va = a.read_array(path), vb = b.read_array(path);
        REQUIRE(va.size() == vb.size());
        for (std::size_t i = 0; i < va.size(); ++i)
            CHECK((std::memcmp(&va[i], &vb[i], sizeof(double)) == 0));  // NaN and -0 too
        if (arr.rows * arr.cols == 0) continue;
        std::vector<std::uint32_t> ma, mb;
        const auto ca = raw_chunks(plain, "/" + path, ma), cb = raw_chunks(packed, "/" + path, mb);
        CHECK(ca == cb);  // the same bytes in the file
        CHECK(ma == mb);
        CHECK(ca.size() == arr.packed.size());
    }
    CHECK(a.attrs("runs/" + run.id).at("data_hash") == b.attrs("runs/" + run.id).at("data_hash"));
}

TEST_CASE("a packed array with the wrong number of chunks is refused", "[output]") {
    RunData run = sample_run();
    pack_arrays(run);
    run.arrays[1].packed.pop_back();
    H5File f = H5File::create(snake_test::tmp("chunks_bad.h5"), {}, {{"run_id", Column::Type::i64, "", "the run"}});
    CHECK_THROWS_WITH(f.write_run(run), Catch::Contains("omega has 2 packed chunks for 3500 rows"));
}
