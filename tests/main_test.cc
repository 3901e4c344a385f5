#define BOOST_TEST_MODULE polyaudit
#include <boost/test/included/unit_test.hpp>
