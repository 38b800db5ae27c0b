// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-operator's HTTP API onto the console: the routes, the body limit, and the error answers
// (http_api.h).
#include "http_api.h"

#include <charconv>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"

namespace vsr::operatorapp {
namespace {

namespace con = vsr::console;
using nlohmann::json;

constexpr std::size_t kMinBody = 1024;
constexpr std::size_t kMaxBody = 16777216;
constexpr const char* kInternal = "internal error in the console (see its log)";

// A request the API refuses; the message names the field or parameter and is shown as is.
class BadRequest : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void sendJson(httplib::Response& res, const json& j, int status = 200) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  // Text from the rover (its messages, its refusals quoting what it was sent) need not be UTF-8:
  // replaced, not a failure of every poll.
  res.set_content(j.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
}

void sendError(httplib::Response& res, int status, const std::string& message) {
  sendJson(res, {{"error", message}}, status);
}

// A command's error: the receipt's shape (the page shows "message"), and "error".
void sendCommandError(httplib::Response& res, int status, const std::string& message) {
  sendJson(res, {{"queued", false}, {"message", message}, {"error", message}}, status);
}

std::string tooLarge(std::size_t limit) {
  return "the request body is larger than the console's limit of " + std::to_string(limit) +
         " bytes (--max-body-bytes)";
}

// What an error status that httplib answered itself means (no handler of ours ran).
std::string statusText(int status, std::size_t limit) {
  switch (status) {
    case 400: return "malformed HTTP request";
    case 404: return "no such page or API path";
    case 405: return "method not allowed on this path";
    case 413: return tooLarge(limit);
    case 414: return "request line too long";
    case 415: return "unsupported Content-Encoding";
    case 416: return "unsatisfiable Range";
    default: break;
  }
  return status >= 500 ? std::string(kInternal)
                       : "request refused (HTTP " + std::to_string(status) + ")";
}

// Runs \p f for \p req: a BadRequest becomes 400 with its message; anything else 500 without
// its details, which go to the log.
template <class F>
void guarded(const httplib::Request& req, httplib::Response& res, bool command, F&& f) {
  try {
    f();
  } catch (const BadRequest& e) {
    if (command) {
      sendCommandError(res, 400, e.what());
    } else {
      sendError(res, 400, e.what());
    }
  } catch (const std::exception& e) {
    spdlog::error("{} {}: {}", req.method, req.path, e.what());
    if (command) {
      sendCommandError(res, 500, kInternal);
    } else {
      sendError(res, 500, kInternal);
    }
  }
}

// Beyond the limit a body is still read, and dropped, up to this many bytes more: a client that
// is still sending then gets the 413 rather than a broken connection. A longer one is cut off.
constexpr std::size_t kDrainBytes = std::size_t{64} << 20U;

// Reads \p req's body into \p body, at most \p limit bytes. False when it could not; \p res then
// holds the answer: 413 beyond the limit, 415 for a form or an unknown encoding, 400 for a body
// that broke off.
bool readBody(const httplib::Request& req, httplib::Response& res,
              const httplib::ContentReader& reader, std::size_t limit, std::string& body) {
  std::size_t seen = 0;
  bool over = false;
  const auto count = [&](std::size_t n) {
    seen += n;
    over = over || seen > limit;
    return seen <= limit + kDrainBytes;
  };
  bool ok = false;
  if (req.is_multipart_form_data()) {
    ok = reader([](const httplib::MultipartFormData&) { return true; },
                [&](const char*, std::size_t n) { return count(n); });
    if (ok && !over) {
      sendCommandError(res, 415, "the console takes a JSON body, not a form");
      return false;
    }
  } else {
    ok = reader([&](const char* data, std::size_t n) {
      if (!count(n)) return false;
      if (!over) body.append(data, n);
      return true;
    });
  }
  // httplib says 413 itself for a Content-Length above the limit (and skips the body).
  if (over || res.status == 413) {
    body.clear();
    sendCommandError(res, 413, tooLarge(limit));
    // Cut off: the rest of the body is still on its way, the connection cannot be reused.
    if (over && !ok) res.set_header("Connection", "close");
    return false;
  }
  if (!ok) {
    if (res.status == 415) {
      sendCommandError(res, 415, "unsupported Content-Encoding");
    } else {
      sendCommandError(res, 400, "the request body could not be read");
    }
    return false;
  }
  return true;
}

// The body as a JSON object (empty: {}). Parsed here, in the HTTP thread, before the console is
// called.
json parseBody(const std::string& body) {
  if (body.find_first_not_of(" \t\r\n") == std::string::npos) return json::object();
  json j;
  try {
    j = json::parse(body);
  } catch (const json::out_of_range&) {
    throw BadRequest("the request body has a number that is not a finite double");
  } catch (const json::exception&) {
    throw BadRequest("the request body is not JSON");
  }
  if (!j.is_object()) throw BadRequest("the request body must be a JSON object");
  return j;
}

const json* member(const json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? nullptr : &*it;
}

double number(const json& j, const char* key) {
  const json* x = member(j, key);
  if (!x) throw BadRequest(std::string("field ") + key + " is missing");
  if (!x->is_number()) throw BadRequest(std::string("field ") + key + " must be a number");
  return x->get<double>();
}

double number(const json& j, const char* key, double fallback) {
  return member(j, key) ? number(j, key) : fallback;
}

bool flag(const json& j, const char* key, bool fallback) {
  const json* x = member(j, key);
  if (!x) return fallback;
  if (!x->is_boolean()) throw BadRequest(std::string("field ") + key + " must be true or false");
  return x->get<bool>();
}

std::string text(const json& j, const char* key) {
  const json* x = member(j, key);
  if (!x) throw BadRequest(std::string("field ") + key + " is missing");
  if (!x->is_string()) throw BadRequest(std::string("field ") + key + " must be a string");
  return x->get<std::string>();
}

std::vector<double> numbers(const json& j, const char* key) {
  const json* x = member(j, key);
  if (!x) throw BadRequest(std::string("field ") + key + " is missing");
  std::vector<double> out;
  if (x->is_array()) {
    for (const json& e : *x) {
      if (!e.is_number()) break;
      out.push_back(e.get<double>());
    }
  }
  if (!x->is_array() || out.size() != x->size()) {
    throw BadRequest(std::string("field ") + key + " must be an array of numbers");
  }
  return out;
}

void sendJpeg(httplib::Response& res, const std::string& data, const std::string& missing) {
  if (data.empty()) {
    sendError(res, 404, missing);
    return;
  }
  res.set_header("Cache-Control", "no-store");
  res.set_content(data, "image/jpeg");
}

}  // namespace

void HttpOptions::validate() const {
  if (maxBodyBytes < kMinBody || maxBodyBytes > kMaxBody) {
    throw InvalidArgument("--max-body-bytes " + std::to_string(maxBodyBytes) + " is outside " +
                          std::to_string(kMinBody) + " .. " + std::to_string(kMaxBody));
  }
}

std::optional<std::size_t> parseIndex(std::string_view text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  std::size_t v = 0;
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
  return v;
}

void addApiRoutes(httplib::Server& server, con::Console& console, const HttpOptions& options) {
  options.validate();
  const std::size_t limit = options.maxBodyBytes;
  // A Content-Length above the limit: httplib skips the body unread and answers 413.
  server.set_payload_max_length(limit);
  // A client that asks first (Expect: 100-continue) is told before it sends the body.
  server.set_expect_100_continue_handler([limit](const httplib::Request& req,
                                                 httplib::Response& res) {
    const std::optional<std::size_t> length = parseIndex(req.get_header_value("Content-Length"));
    if (length && *length > limit) {
      sendError(res, 413, tooLarge(limit));
      return 413;
    }
    return 100;
  });
  // Whatever httplib answered itself gets a short JSON body; ours already have one.
  server.set_error_handler([limit](const httplib::Request&, httplib::Response& res) {
    if (res.body.empty()) sendError(res, res.status, statusText(res.status, limit));
  });
  server.set_exception_handler(
      [](const httplib::Request& req, httplib::Response& res, const std::exception_ptr& ep) {
        std::string what = "an exception that is not a std::exception";
        try {
          if (ep) std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
          // (what says so)
        }
        spdlog::error("{} {}: {}", req.method, req.path, what);
        sendError(res, 500, kInternal);
      });

  server.Get("/api/state", [&console](const httplib::Request& req, httplib::Response& res) {
    guarded(req, res, false, [&] {
      double since = -1e300;
      if (req.has_param("since")) {
        const std::optional<double> v = parseFiniteNumber(req.get_param_value("since"));
        if (!v) throw BadRequest("query parameter since must be a finite number (rover time, s)");
        since = *v;
      }
      sendJson(res, console.state(since));
    });
  });
  server.Get("/api/truth", [&console](const httplib::Request& req, httplib::Response& res) {
    guarded(req, res, false, [&] { sendJson(res, console.truth()); });
  });
  server.Get("/api/image.jpg", [&console](const httplib::Request& req, httplib::Response& res) {
    guarded(req, res, false, [&] {
      std::uint64_t seq = 0;
      double stamp = 0.0;
      const std::string data = console.imageJpeg(&seq, &stamp);
      res.set_header("X-Image-Seq", std::to_string(seq));
      res.set_header("X-Image-Stamp", formatFixed(stamp, 9));
      sendJpeg(res, data, "no image yet");
    });
  });
  server.Get("/api/template.jpg", [&console](const httplib::Request& req, httplib::Response& res) {
    guarded(req, res, false, [&] { sendJpeg(res, console.templateJpeg(), "nothing tracked"); });
  });
  server.Get(R"(/api/panorama/([^/]*)\.jpg)", [&console](const httplib::Request& req,
                                                         httplib::Response& res) {
    guarded(req, res, false, [&] {
      const std::optional<std::size_t> index = parseIndex(req.matches[1].str());
      if (!index) {
        throw BadRequest(
            "the panorama index must be a whole number 0, 1, 2, ... "
            "(/api/panorama/N.jpg)");
      }
      sendJpeg(res, console.panoramaJpeg(*index), "no panorama image " + std::to_string(*index));
    });
  });

  using Command = std::function<con::CommandReceipt(const json&)>;
  const auto post = [&server, limit](const char* path, Command f) {
    server.Post(path,
                [command = std::move(f), limit](const httplib::Request& req, httplib::Response& res,
                                                const httplib::ContentReader& reader) {
                  guarded(req, res, true, [&] {
                    std::string body;
                    if (!readBody(req, res, reader, limit, body)) return;
                    const json j = parseBody(body);
                    const con::CommandReceipt r = command(j);
                    sendJson(res, r.toJson(), r.queued ? 200 : 409);
                  });
                });
  };
  post("/api/designate", [&console](const json& j) {
    return console.designate(number(j, "u"), number(j, "v"), number(j, "stamp"),
                             flag(j, "approach", false), number(j, "stopping_distance", 0.0));
  });
  post("/api/approach", [&console](const json&) { return console.approach(); });
  post("/api/stop", [&console](const json&) { return console.stop(); });
  post("/api/estop", [&console](const json&) { return console.emergencyStop(); });
  post("/api/estop/reset", [&console](const json&) { return console.resetEmergencyStop(); });
  post("/api/look", [&console](const json& j) {
    return console.lookAt(number(j, "pan_deg"), number(j, "tilt_deg"));
  });
  post("/api/parameters",
       [&console](const json& j) { return console.setServoParameters(text(j, "yaml")); });
  post("/api/sequence", [&console](const json& j) {
    return console.uploadSequence(number(j, "u"), number(j, "v"), number(j, "stamp"),
                                  number(j, "stopping_distance", 0.0), numbers(j, "pan_deg"),
                                  number(j, "tilt_deg", 0.0));
  });

  // Every other path: its body is read within the limit too (and dropped), then 404 or 405.
  const auto elsewhere = [limit](int status, const char* message) {
    return [limit, status, message](const httplib::Request& req, httplib::Response& res,
                                    const httplib::ContentReader& reader) {
      guarded(req, res, true, [&] {
        std::string body;
        if (readBody(req, res, reader, limit, body)) sendCommandError(res, status, message);
      });
    };
  };
  server.Post(".*", elsewhere(404, "no such API path"));
  server.Put(".*", elsewhere(405, "method not allowed: the API takes GET and POST"));
  server.Patch(".*", elsewhere(405, "method not allowed: the API takes GET and POST"));
  server.Delete(".*", elsewhere(405, "method not allowed: the API takes GET and POST"));
}

}  // namespace vsr::operatorapp
