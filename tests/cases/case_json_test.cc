// The case format: every double round-trips bit for bit; bad input is refused
// with a message that names the field.
#include <bit>
#include <cfloat>
#include <cmath>

#include <boost/test/unit_test.hpp>

#include "cases/case_json.h"
#include "cases/hexfloat.h"
#include "generate/generators.h"

using namespace polyaudit;

namespace {

std::string read_error(const std::string& text) {
  std::vector<LocatedCase> out;
  std::string err;
  if (parse_case_text(text, "case.json", &out, &err)) return "";
  return err;
}

const char* kSquare = R"("polygon":[[0,0],[4,0],[4,4],[0,4]])";

std::string point_case(const std::string& polygon, const std::string& query) {
  return R"({"kind":"point-in-polygon",)" + polygon + R"(,"query":)" + query + "}";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(cases)

BOOST_AUTO_TEST_CASE(hexfloat_round_trips_every_class_of_double) {
  const double values[] = {0.0,
                           -0.0,
                           0x1p-1074,
                           -0x1p-1074,
                           0x0.fffffffffffffp-1022,
                           DBL_MIN,
                           DBL_MAX,
                           -DBL_MAX,
                           1.0,
                           std::nextafter(1.0, 2.0),
                           std::nextafter(1.0, 0.0),
                           0.1,
                           -3.75,
                           0x1.8p+1,
                           1e300,
                           1e-300,
                           FLT_MAX,
                           FLT_MIN};
  for (double v : values) {
    double back = 1;
    std::string err;
    BOOST_TEST_REQUIRE(parse_double(hexfloat(v), &back, &err), hexfloat(v) << ": " << err);
    BOOST_TEST(std::bit_cast<std::uint64_t>(back) == std::bit_cast<std::uint64_t>(v), hexfloat(v));
  }
  BOOST_TEST(hexfloat(1.5) == "0x1.8p+0");
  BOOST_TEST(hexfloat(-0.0) == "-0x0p+0");
}

BOOST_AUTO_TEST_CASE(generated_cases_round_trip_bitwise) {
  for (Kind k : all_kinds())
    for (std::uint64_t i = 0; i < 500; ++i) {
      const Case c = generate(k, 99, i).value;
      const std::string text = case_to_json(c).dump();
      std::vector<LocatedCase> back;
      std::string err;
      BOOST_TEST_REQUIRE(parse_case_text(text, "gen", &back, &err), err);
      BOOST_TEST(bitwise_equal(back.at(0).value, c), text);
    }
}

BOOST_AUTO_TEST_CASE(decimal_and_numbers_are_accepted) {
  std::vector<LocatedCase> out;
  std::string err;
  const std::string text = point_case(R"("polygon":[["0.5",0],[4,"0x1p+2"],[4.25,4],[-0.0,4]])", R"(["1e-310",2])");
  BOOST_TEST_REQUIRE(parse_case_text(text, "c", &out, &err), err);
  BOOST_TEST(out[0].value.polygon2[0].x == 0.5);
  BOOST_TEST(out[0].value.polygon2[2].x == 4.25);
  BOOST_TEST(std::signbit(out[0].value.polygon2[3].x));  // -0.0 stays -0.0 (a bare -0 is a JSON integer: no sign)
  BOOST_TEST(out[0].value.query2.x == 1e-310);           // subnormal kept
}

BOOST_AUTO_TEST_CASE(bad_input_names_file_line_and_field) {
  BOOST_TEST(read_error(point_case(kSquare, R"(["nan",1])")) == "case.json:1: field 'query[0]': 'nan' is not a number");
  BOOST_TEST(read_error(point_case(kSquare, R"(["inf",1])")) == "case.json:1: field 'query[0]': 'inf' is not a number");
  BOOST_TEST(read_error(point_case(kSquare, R"(["1e999",1])")) ==
             "case.json:1: field 'query[0]': '1e999' overflows to infinity, not a valid coordinate");
  BOOST_TEST(read_error(point_case(kSquare, R"(["0x1p+0abc",1])")) ==
             "case.json:1: field 'query[0]': '0x1p+0abc' has trailing characters");
  BOOST_TEST(read_error(point_case(kSquare, R"(["",1])")) == "case.json:1: field 'query[0]': empty number");
  BOOST_TEST(read_error(point_case(kSquare, R"([true,1])")) ==
             "case.json:1: field 'query[0]': expected a number (hexfloat string or decimal), got boolean");
  BOOST_TEST(read_error(point_case(kSquare, R"([1])")) == "case.json:1: field 'query': expected 2 coordinates, got 1");
  BOOST_TEST(read_error(point_case(R"("polygon":[[0,0],[1,0]])", "[0,0]")) ==
             "case.json:1: field 'polygon': need at least 3 vertices, got 2");
  BOOST_TEST(read_error(point_case(R"("polygon":"square")", "[0,0]")) ==
             "case.json:1: field 'polygon': expected an array of vertices, got string");
  BOOST_TEST(read_error(point_case(R"("polygon":[[0,0],[1,0],[1,"x"]])", "[0,0]")) ==
             "case.json:1: field 'polygon[2][1]': 'x' is not a number");
  BOOST_TEST(read_error(R"({"kind":"point-in-triangle","triangle":[[0,0],[1,0],[1,1],[0,1]],"query":[0,0]})") ==
             "case.json:1: field 'triangle': a triangle must have exactly 3 vertices, got 4");
  BOOST_TEST(read_error(R"({"kind":"point-in-polygon","polygon":[[0,0],[1,0],[1,1]]})") ==
             "case.json:1: field 'query': missing");
  BOOST_TEST(read_error(R"({"kind":"point-in-circle","polygon":[]})") ==
             "case.json:1: field 'kind': unknown kind 'point-in-circle'");
  BOOST_TEST(read_error(R"({"polygon":[]})") == "case.json:1: field 'kind': missing");
  BOOST_TEST(read_error(R"({"kind":7})") == "case.json:1: field 'kind': expected a string, got number");
  BOOST_TEST(read_error(point_case(kSquare, "[0,0]").insert(1, R"("colour":"red",)")) ==
             "case.json:1: field 'colour': unknown field for kind 'point-in-polygon'");
  BOOST_TEST(read_error(point_case(kSquare, "[9007199254740993,0]")) ==
             "case.json:1: field 'query[0]': integer 9007199254740993 is not exactly representable as a double");
  BOOST_TEST(read_error(R"({"kind":"ray-triangle","triangle":[[0,0,0],[1,0,0],[0,1,0]],"ray":{"origin":[0,0,1]}})") ==
             "case.json:1: field 'ray.direction': missing");
  BOOST_TEST(
      read_error(
          R"({"kind":"affine-barycentric","triangle":[[0,0,0],[1,0,0],[0,1,0]],"query":[0,0,0],"transform":[[1,0,0,0]]})") ==
      "case.json:1: field 'transform': expected 3 rows of 4 numbers ([A | d])");
  BOOST_TEST(read_error("[1,2,3]") == "case.json:1: field '(case)': expected an object, got array");
}

BOOST_AUTO_TEST_CASE(trailing_garbage_and_lines_are_located) {
  // JSON Lines: the error names the line of the bad record
  const std::string good = point_case(kSquare, "[1,1]");
  BOOST_TEST(read_error(good + "\n" + point_case(kSquare, R"(["nan",1])") + "\n") ==
             "case.json:2: field 'query[0]': 'nan' is not a number");
  const std::string garbage = read_error(good + " trailing");
  BOOST_TEST(garbage.rfind("case.json:1: invalid JSON:", 0) == 0, garbage);
  const std::string on_line_3 = read_error(good + "\n" + good + "\n{\"kind\": oops}\n");
  BOOST_TEST(on_line_3.rfind("case.json:3: invalid JSON:", 0) == 0, on_line_3);
  BOOST_TEST(read_error("  \n") == "case.json:1: no case in file");
  std::vector<LocatedCase> out;
  std::string err;
  BOOST_TEST(!read_case_file("/nonexistent/case.json", &out, &err));
  BOOST_TEST(err == "/nonexistent/case.json: cannot open: No such file or directory");
}

BOOST_AUTO_TEST_CASE(a_log_record_reads_as_its_case) {
  std::vector<LocatedCase> out;
  std::string err;
  const std::string record = R"({"seed":1,"case":)" + point_case(kSquare, "[1,1]") + "}";
  BOOST_TEST_REQUIRE(parse_case_text(record, "log.jsonl", &out, &err), err);
  BOOST_TEST(out[0].value.query2.x == 1.0);
}

BOOST_AUTO_TEST_SUITE_END()
