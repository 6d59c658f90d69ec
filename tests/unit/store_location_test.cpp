// Where a database is, as messages name it: a PostgreSQL URL's password never shows.
#include <gtest/gtest.h>

#include <string>

#include "accelcal/core/error.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::store {
namespace {

// A URL's password never shows: in the location messages name, and in a client library's
// message that quotes the URL (malformed URLs among them: `db list --db URL` echoed the
// password for 5 of these 19 before).
TEST(StoreLocation, PasswordsNeverShow) {
  const char* urls[] = {
      "postgresql://u:SECRETa@[::1/lab",
      "postgresql://u:SECRETb%zz@host/lab",
      "postgresql://u:SEC@RETc@host/lab",
      "postgresql://u@host/lab?password=SECRETd&password=SECRETe",
      "postgresql://u:SECRETf@host:99999/lab",
      "postgresql://u:SECRETg@host:port/lab",
      "postgresql://u:SECRETh@/lab",
      "postgresql://u:SECRET%69@host/lab",
      "postgresql://u:SECRETj@host/lab?sslmode=bogus",
      "postgresql://u:SECRETk@host/lab?unknown=1",
      "postgres://u:SECRETl@host/lab",
      "postgresql://:SECRETm@host/lab",
      "postgresql://u:SECRETn@@host/lab",
      "postgresql://u:SECRETo@host/lab?password=",
      "postgresql://u:SECRETp@host/lab?password=SECRETq",
      "postgresql://u:SECRETr@host/%zz",
      "postgresql://u:SECRETs@ho st/lab",
      "postgresql://u:SECRET/t@host/lab",
      "postgresql://u:SECRETu@[::1]:5432/lab?connect_timeout=x",
  };
  for (const char* url : urls) {
    const std::string shown = redacted_location(url);
    EXPECT_EQ(shown.find("SECRET"), std::string::npos) << url << " -> " << shown;
    EXPECT_EQ(shown.find("RET"), std::string::npos) << url << " -> " << shown;
    const std::string message = std::string("invalid URI \"") + url + "\" near \"" +
                                (std::string(url).find("SECRET") != std::string::npos
                                     ? std::string(url).substr(std::string(url).find("SECRET"))
                                     : std::string()) +
                                "\"";
    EXPECT_EQ(without_secrets(message, url_secrets(url)).find("SECRET"), std::string::npos) << url;
  }
  EXPECT_EQ(redacted_location("postgresql://lab:pw@127.0.0.1:1/runs"),
            "postgresql://lab@127.0.0.1:1/runs");
  EXPECT_EQ(redacted_location("postgresql://lab@h/db?password=x&sslmode=require"),
            "postgresql://lab@h/db?password=...&sslmode=require");
  EXPECT_EQ(redacted_location("runs.db"), "runs.db");
}

// Opening each of them: the error names the database without any password (libpq's own
// message included).
TEST(StoreLocation, OpeningMalformedUrlsShowsNoPassword) {
  for (const char* url :
       {"postgresql://u:SECRETa@[::1/lab", "postgresql://u:SECRETb%zz@127.0.0.1:1/lab",
        "postgresql://u:SEC@RETc@127.0.0.1:1/lab",
        "postgresql://u@127.0.0.1:1/lab?password=SECRETd&password=SECRETe",
        "postgresql://u:SECRETf@127.0.0.1:99999/lab", "postgresql://u:SECRETr@127.0.0.1:1/%zz",
        "postgresql://u:SECRET/t@127.0.0.1:1/lab"}) {
    try {
      Store s(url);
      ADD_FAILURE() << "opened " << url;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).find("SECRET"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("RET"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace accelcal::store
