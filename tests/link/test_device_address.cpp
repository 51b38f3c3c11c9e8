#include "link/device_address.h"

#include <gtest/gtest.h>

using piezo::link::DeviceAddress;

TEST(DeviceAddress, ParsesTheThreeKinds) {
    QString error;
    auto sim = DeviceAddress::parse(QStringLiteral("sim?profile=paper&speed=50&seed=7"), &error);
    ASSERT_TRUE(sim) << error.toStdString();
    EXPECT_EQ(sim->kind, DeviceAddress::Kind::Sim);
    EXPECT_EQ(sim->sim.profile, "paper");
    EXPECT_DOUBLE_EQ(sim->simSpeed, 50.0);
    EXPECT_EQ(sim->sim.seed, 7u);

    auto tcp = DeviceAddress::parse(QStringLiteral("tcp://127.0.0.1"), &error);
    ASSERT_TRUE(tcp);
    EXPECT_EQ(tcp->port, 5025);
    tcp = DeviceAddress::parse(QStringLiteral("tcp://10.0.0.5:6000"), &error);
    ASSERT_TRUE(tcp);
    EXPECT_EQ(tcp->host, QStringLiteral("10.0.0.5"));
    EXPECT_EQ(tcp->port, 6000);

    auto serial = DeviceAddress::parse(QStringLiteral("serial:/dev/ttyUSB0?baud=9600"), &error);
    ASSERT_TRUE(serial);
    EXPECT_EQ(serial->serialPort, QStringLiteral("/dev/ttyUSB0"));
    EXPECT_EQ(serial->baud, 9600);
    EXPECT_FALSE(serial->dtr);  // never raised unless asked
}

TEST(DeviceAddress, MalformedAddressesSayWhatIsWrong) {
    for (const char* bad : {"", "usb:1", "tcp://", "tcp://host:99999", "sim?speed=fast",
                            "sim?warp=9", "serial:", "serial:/dev/ttyS0?baud=-1", "sim?speed"}) {
        QString error;
        EXPECT_FALSE(DeviceAddress::parse(QString::fromLatin1(bad), &error)) << bad;
        EXPECT_TRUE(error.contains(QStringLiteral("address")))
            << bad << ": " << error.toStdString();
    }
}
