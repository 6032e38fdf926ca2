// The MpiWorld of a build without MPI (compiled here from its own source, whatever this build has).
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/errors.h"
#include "plugin/parallel/mpi_world.h"

namespace ft {
namespace {

class Launcher : public ::testing::Test {
 protected:
  void SetUp() override { Clear(); }
  void TearDown() override { Clear(); }
  static void Clear() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) unsetenv(v);
  }
};

TEST_F(Launcher, AloneOrOneRankIsAWorldOfOne) {
  EXPECT_FALSE(MpiWorld::Built());
  {
    MpiWorld world;
    EXPECT_EQ(world.size(), 1);
    EXPECT_FALSE(world.parallel());
    EXPECT_TRUE(world.AllOk(true));
    EXPECT_FALSE(world.AllOk(false));
  }
  setenv("OMPI_COMM_WORLD_SIZE", "1", 1);
  MpiWorld one;
  EXPECT_EQ(one.size(), 1);
}

TEST_F(Launcher, SeveralRanksAreRefusedWithTheReason) {
  for (const auto& [var, value] : {std::pair{"OMPI_COMM_WORLD_SIZE", "2"}, {"PMI_SIZE", "4"}, {"PMIX_RANK", "0"}}) {
    Clear();
    setenv(var, value, 1);
    try {
      MpiWorld world;
      ADD_FAILURE() << var << "=" << value << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("built without MPI"), std::string::npos) << what;
      EXPECT_NE(what.find("libopenmpi-dev"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace ft
