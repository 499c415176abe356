/* HDF5 part of the hostile-input corpus (run by generate.py: h5cc make_hdf5.c && ./a.out DIR).
 * Each file is small and deliberately wrong in one way; h5_valid.h5 follows Gyroprint's layout
 * (docs/hdf5-layout.md: /gyroprint attrs, /recording/rate [N x C] double with sample_rate_hz,
 * units, channel_names) and is the base for the truncated/corrupt copies made by generate.py. */
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N 512

static double lcg(void) {
    static unsigned long long n = 1234567890ULL;
    n = (16807ULL * n) % 2147483647ULL;
    return 0.02 * ((double)n / 2147483647.0 - 0.5);
}

static hid_t create(const char* dir, const char* name) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    /* Oldest format that the library can write: reproducible bytes, readable by any HDF5. */
    H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_LATEST);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (f < 0) {
        fprintf(stderr, "cannot create %s\n", path);
        exit(1);
    }
    return f;
}

static void attr_double(hid_t obj, const char* name, double v) {
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(obj, name, H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
    H5Aclose(a);
    H5Sclose(s);
}

static void attr_string(hid_t obj, const char* name, const char* v) {
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, strlen(v) + 1);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(obj, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, v);
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
}

static hid_t dataset(hid_t loc, const char* name, int rank, const hsize_t* dims, hid_t type, const void* data,
                     hid_t memtype) {
    hid_t s = H5Screate_simple(rank, dims, NULL);
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(dcpl, 0); /* no time stamps: the files are reproducible */
    hid_t d = H5Dcreate2(loc, name, type, s, lcpl, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl);
    if (data) H5Dwrite(d, memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Pclose(lcpl);
    H5Sclose(s);
    return d;
}

static void gyroprint_group(hid_t f) {
    hid_t g = H5Gcreate2(f, "/gyroprint", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    attr_string(g, "kind", "recording");
    H5Gclose(g);
}

/* A chunked /recording/rate (doubles, 100 Hz) of the given extent; nothing written yet. */
static hid_t chunked_rate(hid_t f, int rank, const hsize_t* dims, const hsize_t* maxd, const hsize_t* chunk) {
    hid_t s = H5Screate_simple(rank, dims, maxd);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, rank, chunk);
    H5Pset_obj_track_times(dcpl, 0);
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    hid_t d = H5Dcreate2(f, "/recording/rate", H5T_IEEE_F64LE, s, lcpl, dcpl, H5P_DEFAULT);
    attr_double(d, "sample_rate_hz", 100.0);
    H5Pclose(lcpl);
    H5Pclose(dcpl);
    H5Sclose(s);
    return d;
}

int main(int argc, char** argv) {
    const char* dir = argc > 1 ? argv[1] : ".";
    static double x[N], x3[N][3];
    for (int i = 0; i < N; ++i) x[i] = lcg();
    for (int i = 0; i < N; ++i)
        for (int k = 0; k < 3; ++k) x3[i][k] = lcg();
    hsize_t d1[1] = {N}, d2[2] = {N, 3};
    hid_t f, d;

    /* Valid: Gyroprint layout, 3 channels at 200 Hz in deg/s. */
    f = create(dir, "h5_valid.h5");
    gyroprint_group(f);
    d = dataset(f, "/recording/rate", 2, d2, H5T_IEEE_F64LE, x3, H5T_NATIVE_DOUBLE);
    attr_double(d, "sample_rate_hz", 200.0);
    attr_string(d, "units", "deg/s");
    H5Dclose(d);
    H5Fclose(f);

    /* Valid: one 1-D int16 dataset somewhere, rate on its group (another tool's file). */
    f = create(dir, "h5_valid_other_tool.h5");
    {
        short xs[N];
        for (int i = 0; i < N; ++i) xs[i] = (short)(1000.0 * x[i] * 100);
        d = dataset(f, "/imu/gyro_z", 1, d1, H5T_STD_I16LE, xs, H5T_NATIVE_SHORT);
        H5Dclose(d);
        hid_t g = H5Gopen2(f, "/imu", H5P_DEFAULT);
        attr_double(g, "fs", 100.0);
        H5Gclose(g);
    }
    H5Fclose(f);

    /* No dataset at all (only the /gyroprint group). */
    f = create(dir, "h5_no_dataset.h5");
    gyroprint_group(f);
    H5Fclose(f);

    /* The named dataset is missing: /recording exists, /recording/rate does not; there is a
     * 2-D dataset elsewhere so no "only 1-D dataset" fallback applies. */
    f = create(dir, "h5_missing_dataset.h5");
    gyroprint_group(f);
    d = dataset(f, "/recording/other", 2, d2, H5T_IEEE_F64LE, x3, H5T_NATIVE_DOUBLE);
    H5Dclose(d);
    H5Fclose(f);

    /* Several 1-D datasets: ambiguous without --dataset. */
    f = create(dir, "h5_ambiguous.h5");
    d = dataset(f, "/a", 1, d1, H5T_IEEE_F64LE, x, H5T_NATIVE_DOUBLE);
    attr_double(d, "sample_rate_hz", 100.0);
    H5Dclose(d);
    d = dataset(f, "/b", 1, d1, H5T_IEEE_F64LE, x, H5T_NATIVE_DOUBLE);
    attr_double(d, "sample_rate_hz", 100.0);
    H5Dclose(d);
    H5Fclose(f);

    /* Wrong type: /recording/rate holds fixed-length strings. */
    f = create(dir, "h5_wrong_type_string.h5");
    gyroprint_group(f);
    {
        hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, 8);
        static char s[N][8];
        for (int i = 0; i < N; ++i) snprintf(s[i], 8, "%d", i);
        d = dataset(f, "/recording/rate", 1, d1, t, s, t);
        attr_double(d, "sample_rate_hz", 100.0);
        H5Dclose(d);
        H5Tclose(t);
    }
    H5Fclose(f);

    /* Wrong type: compound {t, w}. */
    f = create(dir, "h5_wrong_type_compound.h5");
    gyroprint_group(f);
    {
        typedef struct { double t; double w; } rec_t;
        static rec_t r[N];
        for (int i = 0; i < N; ++i) { r[i].t = i / 100.0; r[i].w = x[i]; }
        hid_t t = H5Tcreate(H5T_COMPOUND, sizeof(rec_t));
        H5Tinsert(t, "t", HOFFSET(rec_t, t), H5T_NATIVE_DOUBLE);
        H5Tinsert(t, "w", HOFFSET(rec_t, w), H5T_NATIVE_DOUBLE);
        d = dataset(f, "/recording/rate", 1, d1, t, r, t);
        attr_double(d, "sample_rate_hz", 100.0);
        H5Dclose(d);
        H5Tclose(t);
    }
    H5Fclose(f);

    /* Wrong rank: 3-D [8 x 8 x 8]. */
    f = create(dir, "h5_wrong_rank3.h5");
    gyroprint_group(f);
    {
        hsize_t d3[3] = {8, 8, 8};
        d = dataset(f, "/recording/rate", 3, d3, H5T_IEEE_F64LE, x, H5T_NATIVE_DOUBLE);
        attr_double(d, "sample_rate_hz", 100.0);
        H5Dclose(d);
    }
    H5Fclose(f);

    /* Scalar dataset (rank 0). */
    f = create(dir, "h5_wrong_rank0.h5");
    gyroprint_group(f);
    {
        hid_t s = H5Screate(H5S_SCALAR);
        hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
        H5Pset_create_intermediate_group(lcpl, 1);
        hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_obj_track_times(dcpl, 0);
        d = H5Dcreate2(f, "/recording/rate", H5T_IEEE_F64LE, s, lcpl, dcpl, H5P_DEFAULT);
        H5Pclose(dcpl);
        H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x);
        attr_double(d, "sample_rate_hz", 100.0);
        H5Dclose(d);
        H5Pclose(lcpl);
        H5Sclose(s);
    }
    H5Fclose(f);

    /* A group where the dataset should be. */
    f = create(dir, "h5_group_not_dataset.h5");
    gyroprint_group(f);
    {
        hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
        H5Pset_create_intermediate_group(lcpl, 1);
        hid_t g = H5Gcreate2(f, "/recording/rate", lcpl, H5P_DEFAULT, H5P_DEFAULT);
        H5Gclose(g);
        H5Pclose(lcpl);
    }
    H5Fclose(f);

    /* No sample rate anywhere (no attribute, no time dataset). */
    f = create(dir, "h5_no_rate.h5");
    gyroprint_group(f);
    d = dataset(f, "/recording/rate", 1, d1, H5T_IEEE_F64LE, x, H5T_NATIVE_DOUBLE);
    attr_string(d, "units", "rad/s");
    H5Dclose(d);
    H5Fclose(f);

    /* Sample rate attribute is negative / a string. */
    f = create(dir, "h5_bad_rate.h5");
    gyroprint_group(f);
    d = dataset(f, "/recording/rate", 1, d1, H5T_IEEE_F64LE, x, H5T_NATIVE_DOUBLE);
    attr_double(d, "sample_rate_hz", -5.0);
    H5Dclose(d);
    H5Fclose(f);

    /* NaN inside the data. */
    f = create(dir, "h5_nan.h5");
    gyroprint_group(f);
    {
        double y[N];
        memcpy(y, x, sizeof y);
        y[77] = 0.0 / 0.0;
        d = dataset(f, "/recording/rate", 1, d1, H5T_IEEE_F64LE, y, H5T_NATIVE_DOUBLE);
        attr_double(d, "sample_rate_hz", 100.0);
        H5Dclose(d);
    }
    H5Fclose(f);

    /* Empty (0-length) and 1-sample datasets. */
    f = create(dir, "h5_empty_dataset.h5");
    gyroprint_group(f);
    {
        hsize_t d0[1] = {0};
        d = dataset(f, "/recording/rate", 1, d0, H5T_IEEE_F64LE, NULL, H5T_NATIVE_DOUBLE);
        attr_double(d, "sample_rate_hz", 100.0);
        H5Dclose(d);
    }
    H5Fclose(f);
    f = create(dir, "h5_one_sample.h5");
    gyroprint_group(f);
    {
        hsize_t one[1] = {1};
        d = dataset(f, "/recording/rate", 1, one, H5T_IEEE_F64LE, x, H5T_NATIVE_DOUBLE);
        attr_double(d, "sample_rate_hz", 100.0);
        H5Dclose(d);
    }
    H5Fclose(f);

    /* Time dataset beside the data that goes backwards at sample 100. */
    f = create(dir, "h5_time_backwards.h5");
    gyroprint_group(f);
    {
        double t[N];
        for (int i = 0; i < N; ++i) t[i] = i / 100.0;
        t[100] = t[98];
        d = dataset(f, "/recording/rate", 1, d1, H5T_IEEE_F64LE, x, H5T_NATIVE_DOUBLE);
        H5Dclose(d);
        d = dataset(f, "/recording/time", 1, d1, H5T_IEEE_F64LE, t, H5T_NATIVE_DOUBLE);
        attr_string(d, "units", "s");
        H5Dclose(d);
    }
    H5Fclose(f);

    /* Chunked dataset whose declared extent is huge (2^40 x 3) but has no data written:
     * a reader must not try to allocate 26 TB. */
    f = create(dir, "h5_huge_extent.h5");
    gyroprint_group(f);
    {
        hsize_t dims[2] = {(hsize_t)1 << 40, 3}, maxd[2] = {H5S_UNLIMITED, 3}, chunk[2] = {1024, 3};
        H5Dclose(chunked_rate(f, 2, dims, maxd, chunk));
    }
    H5Fclose(f);

    /* Chunked dataset extended to 200000 rows of which only the first chunk (1024) was written,
     * as a logger that died after H5Dset_extent leaves it: the rest would read as fill values
     * (zeros), silently wrong numbers. */
    f = create(dir, "h5_extended_unwritten.h5");
    gyroprint_group(f);
    {
        hsize_t dims[1] = {200000}, maxd[1] = {H5S_UNLIMITED}, chunk[1] = {1024};
        d = chunked_rate(f, 1, dims, maxd, chunk);
        static double first[1024];
        for (int i = 0; i < 1024; ++i) first[i] = 0.01 * ((i * 7919) % 200 - 100);
        hsize_t start[1] = {0}, count[1] = {1024};
        hid_t fs = H5Dget_space(d);
        H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL);
        hid_t ms = H5Screate_simple(1, count, NULL);
        H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, first);
        H5Sclose(ms);
        H5Sclose(fs);
        H5Dclose(d);
    }
    H5Fclose(f);
    return 0;
}
