// Restart and data files: every coefficient and setting to the last digit, forces continued
// bit for bit, the restart record's layout tag (another layout is an error, the untagged
// first layout is read), a file with a value out of bounds refused.  A new test of
// write_restart, read_restart, write_data or read_data goes here (the walls' restart records:
// test_wall, test_wall_region; a deck resumed: tests/checkpoint).
#include "reference_model.h"

#include <cstdio>
#include <cstdlib>

using namespace grancoh_test;

namespace {

TEST(Style, RestartCarriesTheCoefficients)
{
  const std::string file = testing::TempDir() + "grancoh_restart.bin";
  const Coeffs c{1e3, 10.0, 0.05, 30.0, 0.5};
  Vec f_before, t_before;
  {
    Lammps L;
    pair_setup(L);
    set_motion(L, 1, {0.3, 0.2, -0.1}, {0.5, 0, 1});
    L.cmds({"pair_style gran/hooke/cohesive overlap/warn 0.3", c.pair_coeff(), "run 0 post no",
            "write_restart " + file});
    f_before = L.force(1);
    t_before = L.torque(1);
  }
  Lammps L;
  L.cmds({"read_restart " + file, "comm_modify vel yes", "run 0 post no"});
  for (int k = 0; k < 3; k++) {
    EXPECT_DOUBLE_EQ(L.force(1)[k], f_before[k]);
    EXPECT_DOUBLE_EQ(L.torque(1)[k], t_before[k]);
  }
  int dim = 0;
  auto **mu = static_cast<double **>(L.lmp->force->pair->extract("mu", dim));
  ASSERT_NE(mu, nullptr);
  EXPECT_EQ(mu[1][1], 0.5);
  std::remove(file.c_str());
}

TEST(Style, DataFileRoundTrip)
{
  const std::string file = testing::TempDir() + "grancoh.data";
  Vec f_before;
  {
    Lammps L;
    two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.95, 0, 0}, "on", 2);
    L.cmds({"create_atoms 1 single 0 2.0 0 units box", "set atom 3 diameter 2.0", "set atom 3 mass 1.0",
            "set atom 3 type 2"});
    // never mixed: 1 2 set explicitly, so write_data must write all pairs
    L.cmds({"pair_coeff 1 1 kn 1e3 gamman 10 range 0.05", "pair_coeff 2 2 kn 4e3",
            "pair_coeff 1 2 kn 2e3 range 0.1", "run 0 post no", "write_data " + file + " pair ij"});
    f_before = L.force(1);
  }
  Lammps L;
  L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "boundary f f f",
          "comm_modify vel yes", "pair_style gran/hooke/cohesive", "read_data " + file, "run 0 post no"});
  for (int k = 0; k < 3; k++) EXPECT_DOUBLE_EQ(L.force(1)[k], f_before[k]);
  int dim = 0;
  auto **range = static_cast<double **>(L.lmp->force->pair->extract("range", dim));
  EXPECT_EQ(range[1][2], 0.1);
  std::remove(file.c_str());
}

/* ---------------------------------------------------------------------- */
// Restart and data files carry every setting to the last digit

const std::vector<std::string> MANY_DIGITS = {
    "pair_coeff 1 1 kn 1234.5678901234567 gamman 0.12345678901234567 range 0.012345678901234567 "
    "gammas 23.456789012345678 mu 0.34567890123456789",
    "pair_coeff 2 2 kn 2345.6789012345678 gamman 0.23456789012345678 range 0.023456789012345678 "
    "gammas 34.567890123456789 mu 0.45678901234567891",
    "pair_coeff 1 2 kn 3456.7890123456789 gamman 0.34567890123456789 range 0.034567890123456789 "
    "gammas 45.678901234567891 mu 0.56789012345678912"};

std::vector<double> all_coeffs(Lammps &L)
{
  std::vector<double> out;
  for (const char *key : {"kn", "gamman", "range", "gammas", "mu"}) {
    int dim = 0;
    auto **c = static_cast<double **>(L.lmp->force->pair->extract(key, dim));
    for (int i = 1; i <= 2; i++)
      for (int j = 1; j <= 2; j++) out.push_back(c[i][j]);
  }
  return out;
}

// atoms 1 (type 1) and 2 (type 2) overlapping by 0.15 (R_i + R_j)
void two_types(Lammps &L)
{
  two_particles(L, 3, 1.0, 1.0, {0, 0, 0}, {1.7, 0, 0}, "on", 2);
  L.cmd("set atom 2 type 2");
}

TEST(Files, RestartKeepsEverySettingToTheLastDigit)
{
  const std::string file = testing::TempDir() + "full_precision.restart";
  const double warn = 0.12345678901234568, cutoff = 4.3210987654321;
  std::vector<double> before;
  {
    Lammps L;
    two_types(L);
    L.cmd("pair_style gran/hooke/cohesive overlap/warn " + num(warn) + " cutoff " + num(cutoff));
    L.cmds(MANY_DIGITS);
    const std::string text = logged(L, "restart_before", {"run 0 post no"});
    ASSERT_NE(text.find("exceeds overlap/warn " + num(warn).substr(0, 8)), std::string::npos) << text;
    EXPECT_EQ(L.lmp->force->pair->cutforce, cutoff);
    before = all_coeffs(L);
    L.cmd("write_restart " + file);
  }
  Lammps L;
  L.cmds({"read_restart " + file, "comm_modify vel yes"});
  const std::string text = logged(L, "restart_after", {"run 0 post no"});
  EXPECT_NE(text.find("exceeds overlap/warn " + num(warn).substr(0, 8)), std::string::npos)
      << "overlap/warn from the file: " << text;
  EXPECT_EQ(L.lmp->force->pair->cutforce, cutoff) << "cutoff from the file";
  const std::vector<double> after = all_coeffs(L);
  for (size_t k = 0; k < before.size(); k++) EXPECT_EQ(after[k], before[k]) << "coefficient " << k;
  std::remove(file.c_str());
}

TEST(Files, DataFileKeepsEveryCoefficientToTheLastDigit)
{
  for (const std::string mode : {"ii", "ij"}) {
    const std::string file = testing::TempDir() + "full_precision_" + mode + ".data";
    std::vector<double> before;
    {
      Lammps L;
      two_types(L);
      L.cmds({MANY_DIGITS[0], MANY_DIGITS[1]});
      if (mode == "ij") L.cmd(MANY_DIGITS[2]);    // pair ii would lose a pair set by hand
      L.cmds({"run 0 post no", "write_data " + file + " pair " + mode});
      before = all_coeffs(L);
    }
    Lammps L;
    L.cmds({"units lj", "atom_style sphere", "atom_modify map array", "boundary f f f",
            "comm_modify vel yes", "pair_style gran/hooke/cohesive", "read_data " + file, "run 0 post no"});
    const std::vector<double> after = all_coeffs(L);
    for (size_t k = 0; k < before.size(); k++) EXPECT_EQ(after[k], before[k]) << "pair " << mode << " coefficient " << k;
    std::remove(file.c_str());
  }
}

TEST(AdaptBounds, RestartFileWithAValueOutOfBounds)
{
  // a restart file whose gamman was changed on disk to a negative value: read_restart takes
  // it, the next run refuses it
  const std::string file = testing::TempDir() + "negative.restart";
  const double gamman = 12.345678901234567;
  {
    Lammps L;
    two_discs_2d(L);
    L.cmds({"pair_coeff * * kn 1e4 gamman " + num(gamman), "run 0 post no", "write_restart " + file});
  }
  std::string bytes = read_file(file);
  const std::string was(reinterpret_cast<const char *>(&gamman), sizeof gamman);
  const double negative = -gamman;
  const std::string now(reinterpret_cast<const char *>(&negative), sizeof negative);
  size_t at = 0;
  int hits = 0;
  while ((at = bytes.find(was, at)) != std::string::npos) bytes.replace(at, was.size(), now), hits++;
  ASSERT_GT(hits, 0) << "gamman is stored in the file";
  std::ofstream(file, std::ios::binary) << bytes;
  Lammps L;
  L.cmds({"read_restart " + file, "comm_modify vel yes"});
  const std::string msg = L.error_of("run 0 post no");
  EXPECT_NE(msg.find("gamman of types 1 1 is -12.345678901234567"), std::string::npos) << msg;
}

// a restart file of the style as written, and its settings' head (tag, layout, coefficients)
std::string tagged_restart(const std::string &file)
{
  Lammps L;
  two_discs_2d(L);
  L.cmds({"pair_coeff * * kn 1e4 gamman 7.5", "run 0 post no", "write_restart " + file});
  return read_file(file);
}

std::string head_of(int layout, int ncoeffs)
{
  const int head[3] = {0x484f4347, layout, ncoeffs};
  return std::string(reinterpret_cast<const char *>(head), sizeof head);
}

void write_bytes(const std::string &file, const std::string &bytes)
{
  std::ofstream(file, std::ios::binary) << bytes;
}

TEST(RestartLayout, AnotherLayoutIsAnError)
{
  const std::string file = testing::TempDir() + "layout.restart";
  std::string bytes = tagged_restart(file);
  const size_t at = bytes.find(head_of(2, 5));
  ASSERT_NE(at, std::string::npos) << "the head is in the file";
  for (const auto &other : {head_of(3, 5), head_of(2, 6)}) {
    write_bytes(file, bytes.substr(0, at) + other + bytes.substr(at + other.size()));
    Lammps L;
    const std::string msg = L.error_of("read_restart " + file);
    EXPECT_NE(msg.find("the restart file has layout"), std::string::npos) << msg;
  }
}

TEST(RestartLayout, UntaggedFilesOfTheFirstLayoutAreRead)
{
  // a file of version 0.1: the same settings and coefficients without the head
  const std::string file = testing::TempDir() + "untagged.restart";
  const std::string bytes = tagged_restart(file);
  const size_t at = bytes.find(head_of(2, 5));
  ASSERT_NE(at, std::string::npos);
  write_bytes(file, bytes.substr(0, at) + bytes.substr(at + 12));
  Lammps L;
  L.cmds({"read_restart " + file, "comm_modify vel yes", "run 0 post no"});
  int dim = 0;
  auto **gamman = (double **) L.lmp->force->pair->extract("gamman", dim);
  EXPECT_EQ(gamman[1][2], 7.5);
  EXPECT_NEAR(L.force(2)[0], 1e4 * 0.01, 1e-9);
}

}    // namespace
