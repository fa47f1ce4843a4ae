#pragma once
// The page's files, embedded at build time from web/ (embed_assets.cmake writes web_assets.cpp).
#include <span>
#include <string_view>

namespace midas::server {

struct Asset {
  std::string_view path;          // "/index.html", "/app.js", ...
  std::string_view content_type;  // "text/html; charset=utf-8", ...
  std::string_view body;
};

std::span<const Asset> assets();
// nullptr when `path` is not an asset ("/" is "/index.html").
const Asset* find_asset(std::string_view path);

}  // namespace midas::server
