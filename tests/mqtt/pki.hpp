#pragma once
// Throwaway certificates for the TLS tests, made at test time with the openssl command line in a
// directory the caller owns: a CA, the broker's certificate for 127.0.0.1 and localhost signed by
// it, a client certificate signed by it, and another CA that signed neither. EC P-256 keys,
// valid for two days, unencrypted (and one encrypted copy of the client key, for the check that
// refuses it). No openssl is a failure, never a skip: scripts/setup installs it.
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace midas::mqtt::testing {

inline const char* kOpenssl = "/usr/bin/openssl";

class TestPki {
 public:
  explicit TestPki(std::string dir) : dir_(std::move(dir)) {
    if (::access(kOpenssl, X_OK) != 0)
      throw std::runtime_error(std::string("no ") + kOpenssl + " to make the test certificates (scripts/setup installs openssl)");
    self_signed_ca("ca", "midas test CA");
    self_signed_ca("other-ca", "a CA that signed nothing here");
    write("server.ext", "subjectAltName=IP:127.0.0.1,DNS:localhost\nextendedKeyUsage=serverAuth\n");
    signed_by_ca("server", "127.0.0.1", "server.ext", 2);
    write("client.ext", "extendedKeyUsage=clientAuth\n");
    signed_by_ca("client", "midas component", "client.ext", 3);
    run("pkey -in " + file("client.key") + " -aes256 -passout pass:midas -out " + file("client-encrypted.key"));
  }

  std::string ca() const { return file("ca.pem"); }
  std::string other_ca() const { return file("other-ca.pem"); }
  std::string server_cert() const { return file("server.pem"); }
  std::string server_key() const { return file("server.key"); }
  std::string client_cert() const { return file("client.pem"); }
  std::string client_key() const { return file("client.key"); }
  std::string client_key_encrypted() const { return file("client-encrypted.key"); }

 private:
  std::string file(const std::string& name) const { return dir_ + "/" + name; }

  void write(const std::string& name, const std::string& text) const { std::ofstream(file(name)) << text; }

  // openssl ARGS, its output kept in openssl.log for the error.
  void run(const std::string& args) const {
    std::string log = file("openssl.log");
    std::string cmd = std::string(kOpenssl) + " " + args + " >>" + log + " 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      std::ifstream in(log);
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      throw std::runtime_error("openssl " + args + " failed:\n" + text);
    }
  }

  static std::string new_key() { return "-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes"; }

  void self_signed_ca(const std::string& name, const std::string& cn) const {
    run("req -x509 " + new_key() + " -keyout " + file(name + ".key") + " -out " + file(name + ".pem") +
        " -days 2 -subj '/CN=" + cn + "' -addext basicConstraints=critical,CA:TRUE -addext keyUsage=critical,keyCertSign,cRLSign");
  }

  void signed_by_ca(const std::string& name, const std::string& cn, const std::string& ext, int serial) const {
    run("req " + new_key() + " -keyout " + file(name + ".key") + " -out " + file(name + ".csr") + " -subj '/CN=" + cn + "'");
    run("x509 -req -in " + file(name + ".csr") + " -CA " + ca() + " -CAkey " + file("ca.key") + " -set_serial " +
        std::to_string(serial) + " -days 2 -extfile " + file(ext) + " -out " + file(name + ".pem"));
  }

  std::string dir_;
};

}  // namespace midas::mqtt::testing
