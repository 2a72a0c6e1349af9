#include "llm/fake_server.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>

#include <httplib.h>

namespace cottl::testing {

std::string completion_body(const std::vector<std::string>& choices, int prompt_tokens,
                            int completion_tokens) {
  nlohmann::json c = nlohmann::json::array();
  for (std::size_t i = 0; i < choices.size(); ++i)
    c.push_back({{"index", i},
                 {"message", {{"role", "assistant"}, {"content", choices[i]}}},
                 {"finish_reason", "stop"}});
  return nlohmann::json{{"id", "cmpl-test"},
                        {"object", "chat.completion"},
                        {"choices", c},
                        {"usage",
                         {{"prompt_tokens", prompt_tokens},
                          {"completion_tokens", completion_tokens},
                          {"total_tokens", prompt_tokens + completion_tokens}}}}
      .dump();
}

struct fake_server::impl {
  httplib::Server server;
  std::thread thread;
  int port = 0;
  handler h;
  mutable std::mutex m;
  std::condition_variable stopping_cv;
  bool stopping = false;
  std::vector<received> log;
};

fake_server::fake_server(std::vector<reply> script)
    : fake_server([script = std::move(script)](const received&, std::size_t i) {
        if (i < script.size()) return script[i];
        return reply{.status = 500, .body = R"({"error":{"message":"script exhausted"}})"};
      }) {}

fake_server::fake_server(handler h) : impl_(std::make_unique<impl>()) {
  impl_->h = std::move(h);
  impl* p = impl_.get();
  p->server.Post("/v1/chat/completions", [p](const httplib::Request& req, httplib::Response& res) {
    received got;
    got.raw_body = req.body;
    got.body = nlohmann::json::parse(req.body, nullptr, false);
    if (got.body.is_discarded()) got.body = nullptr;
    for (const auto& [k, v] : req.headers) {
      std::string name = k;
      std::transform(name.begin(), name.end(), name.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      got.headers[name] = v;
    }
    std::size_t index = 0;
    {
      std::lock_guard lock(p->m);
      index = p->log.size();
      p->log.push_back(got);
    }
    const reply r = p->h(got, index);
    if (r.hang) {
      std::unique_lock lock(p->m);
      p->stopping_cv.wait(lock, [p] { return p->stopping; });
      return;
    }
    res.status = r.status;
    for (const auto& [k, v] : r.headers) res.set_header(k, v);
    res.set_content(r.body, "application/json");
  });
  p->port = p->server.bind_to_any_port("127.0.0.1");
  p->thread = std::thread([p] { p->server.listen_after_bind(); });
  // Bounded: a server that cannot start fails the test instead of hanging it.
  for (int i = 0; i < 5000 && !p->server.is_running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

fake_server::~fake_server() {
  {
    std::lock_guard lock(impl_->m);
    impl_->stopping = true;
  }
  impl_->stopping_cv.notify_all();
  impl_->server.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

std::string fake_server::base_url() const {
  return "http://127.0.0.1:" + std::to_string(impl_->port) + "/v1";
}

std::vector<received> fake_server::requests() const {
  std::lock_guard lock(impl_->m);
  return impl_->log;
}

}  // namespace cottl::testing
