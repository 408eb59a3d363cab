// Times the representations of the reference job's result (clients/examples/blade0_stagger30.json:
// 4 blades, 4000 steps): the JSON text by nlohmann::json::dump and by json_text, the CSV and the
// .npz, and reading the JSON back. Prints the median CPU time of repeats and the sizes.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "cpu_time.h"
#include "job_request.h"
#include "json_text.h"
#include "result_tables.h"
#include "service_limits.h"

using Json = nlohmann::json;

int main() {
  std::ifstream file(INDICIAL_SOURCE_DIR "/clients/examples/blade0_stagger30.json");
  const Json request = Json::parse(file);
  const Json result = *indicial::service::job_result_document(
      request, indicial::service::Limits{}, nullptr,
      [](indicial::service::JobPhase, double) { return true; });
  const std::string dumped = result.dump();
  const std::string written = indicial::service::json_text(result);
  const std::string csv = indicial::service::result_csv(result);
  const std::string npz = indicial::service::result_npz(result);
  std::printf("reference job result (4 blades, 4000 steps), median CPU time of 21 repeats\n");
  std::printf("  JSON by nlohmann dump:  %8.2f ms  %9zu bytes\n",
              median_thread_cpu_milliseconds(21, [&] { (void)result.dump(); }), dumped.size());
  std::printf(
      "  JSON by json_text:      %8.2f ms  %9zu bytes  (reads back %s)\n",
      median_thread_cpu_milliseconds(21, [&] { (void)indicial::service::json_text(result); }),
      written.size(), Json::parse(written) == result ? "equal" : "DIFFERENT");
  std::printf(
      "  CSV (result_csv):       %8.2f ms  %9zu bytes\n",
      median_thread_cpu_milliseconds(21, [&] { (void)indicial::service::result_csv(result); }),
      csv.size());
  std::printf(
      "  .npz (result_npz):      %8.2f ms  %9zu bytes\n",
      median_thread_cpu_milliseconds(21, [&] { (void)indicial::service::result_npz(result); }),
      npz.size());
  std::size_t parsed_fields = 0;  // keeps the parse from being optimised away
  std::printf("  JSON parse (nlohmann):  %8.2f ms\n", median_thread_cpu_milliseconds(21, [&] {
                parsed_fields = Json::parse(written).size();
              }));
  std::printf("  (%zu top-level fields)\n", parsed_fields);
  return 0;
}
