// planner/src/chunked_vector.hpp against std::vector, the oracle: the same
// elements at every index as both grow across many chunks, and an element's
// address unchanged from its push to the end.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "chunked_vector.hpp"

using parkstack::planner::detail::ChunkedVector;

TEST(ChunkedVector, HoldsWhatAVectorHoldsAndNeverMovesIt) {
  ChunkedVector<std::string, 3> chunked;  // chunks of 8: 1,000 pushes make 125 of them
  std::vector<std::string> oracle;
  std::vector<const std::string*> first_address;
  for (int i = 0; i < 1000; ++i) {
    const std::string value = "node " + std::to_string(i * 7919 % 1000);
    chunked.push_back(value);
    oracle.push_back(value);
    first_address.push_back(&chunked[static_cast<std::size_t>(i)]);
    ASSERT_EQ(chunked.size(), oracle.size());
  }
  chunked[500] += " changed";
  oracle[500] += " changed";
  const ChunkedVector<std::string, 3>& read_only = chunked;
  for (std::size_t i = 0; i < oracle.size(); ++i) {
    EXPECT_EQ(read_only[i], oracle[i]) << i;
    EXPECT_EQ(&read_only[i], first_address[i]) << i;
  }
}
