#include "mqtt_client.hpp"

#include <QMetaObject>

#include <mosquitto.h>

#include <chrono>

namespace waymark::vda5050 {
namespace {

struct LibraryInit {
    LibraryInit() { mosquitto_lib_init(); }
    ~LibraryInit() { mosquitto_lib_cleanup(); }
};

void initLibrary() {
    static LibraryInit init;
}

} // namespace

MqttClient::MqttClient(MqttOptions options, QObject* parent)
    : QObject(parent), options_(std::move(options)) {
    initLibrary();
    const QByteArray id = options_.clientId.toUtf8();
    mosq_ = mosquitto_new(id.isEmpty() ? nullptr : id.constData(), true, this);
    if (!mosq_)
        return;
    mosquitto_int_option(mosq_, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311);
    mosquitto_connect_callback_set(mosq_, &MqttClient::onConnect);
    mosquitto_disconnect_callback_set(mosq_, &MqttClient::onDisconnect);
    mosquitto_message_callback_set(mosq_, &MqttClient::onMessage);
    mosquitto_publish_callback_set(mosq_, &MqttClient::onPublish);
    mosquitto_reconnect_delay_set(mosq_, 1, 10, true);
}

MqttClient::~MqttClient() {
    if (!mosq_)
        return;
    if (started_) {
        mosquitto_disconnect(mosq_);
        mosquitto_loop_stop(mosq_, true);
    }
    mosquitto_destroy(mosq_);
}

void MqttClient::setWill(const QString& topic, const QByteArray& payload, int qos, bool retain) {
    if (mosq_)
        mosquitto_will_set(mosq_, topic.toUtf8().constData(), int(payload.size()),
                           payload.constData(), qos, retain);
}

bool MqttClient::start(QString& error) {
    if (!mosq_) {
        error = QStringLiteral("cannot create an MQTT client");
        return false;
    }
    if (!options_.username.isEmpty() &&
        mosquitto_username_pw_set(
            mosq_, options_.username.toUtf8().constData(),
            options_.password.isEmpty() ? nullptr : options_.password.toUtf8().constData()) !=
            MOSQ_ERR_SUCCESS) {
        error = QStringLiteral("cannot set the MQTT credentials");
        return false;
    }
    if (options_.tls) {
        const QByteArray ca = options_.caFile.toUtf8();
        const int rc =
            mosquitto_tls_set(mosq_, ca.isEmpty() ? nullptr : ca.constData(),
                              ca.isEmpty() ? "/etc/ssl/certs" : nullptr, nullptr, nullptr, nullptr);
        if (rc != MOSQ_ERR_SUCCESS) {
            error = QStringLiteral("MQTT TLS: %1").arg(QString::fromUtf8(mosquitto_strerror(rc)));
            return false;
        }
    }
    // connect_async may fail at once (the broker is down); the loop thread keeps retrying.
    mosquitto_connect_async(mosq_, options_.host.toUtf8().constData(), options_.port,
                            options_.keepaliveS);
    const int rc = mosquitto_loop_start(mosq_);
    if (rc != MOSQ_ERR_SUCCESS) {
        error = QStringLiteral("MQTT: %1").arg(QString::fromUtf8(mosquitto_strerror(rc)));
        return false;
    }
    started_ = true;
    return true;
}

bool MqttClient::publish(const QString& topic, const QByteArray& payload, int qos, bool retain) {
    if (!mosq_ || !connected_)
        return false;
    return mosquitto_publish(mosq_, nullptr, topic.toUtf8().constData(), int(payload.size()),
                             payload.constData(), qos, retain) == MOSQ_ERR_SUCCESS;
}

void MqttClient::finish(const QString& topic, const QByteArray& payload, bool retain) {
    if (!mosq_ || !started_)
        return;
    int mid = 0;
    if (connected_ &&
        mosquitto_publish(mosq_, &mid, topic.toUtf8().constData(), int(payload.size()),
                          payload.constData(), 1, retain) == MOSQ_ERR_SUCCESS) {
        std::unique_lock lock(mutex_);
        publishedCv_.wait_for(lock, std::chrono::seconds(2),
                              [&] { return published_.count(mid) > 0; });
    }
    mosquitto_disconnect(mosq_);
    mosquitto_loop_stop(mosq_, false);
    started_ = false;
    connected_ = false;
}

// --- Callbacks, on the network thread: hand over to the owner's thread.

void MqttClient::onConnect(mosquitto* m, void* self, int rc) {
    auto* c = static_cast<MqttClient*>(self);
    if (rc != 0) {
        const QString why = QString::fromUtf8(mosquitto_connack_string(rc));
        QMetaObject::invokeMethod(
            c, [c, why] { emit c->disconnected(why); }, Qt::QueuedConnection);
        return;
    }
    for (const QString& t : c->subscriptions_)
        mosquitto_subscribe(m, nullptr, t.toUtf8().constData(), 0);
    c->connected_ = true;
    QMetaObject::invokeMethod(
        c, [c] { emit c->connected(); }, Qt::QueuedConnection);
}

void MqttClient::onDisconnect(mosquitto*, void* self, int rc) {
    auto* c = static_cast<MqttClient*>(self);
    c->connected_ = false;
    const QString why =
        rc == 0
            ? QStringLiteral("disconnected")
            : QStringLiteral("connection lost (%1)").arg(QString::fromUtf8(mosquitto_strerror(rc)));
    QMetaObject::invokeMethod(
        c, [c, why] { emit c->disconnected(why); }, Qt::QueuedConnection);
}

void MqttClient::onMessage(mosquitto*, void* self, const mosquitto_message* m) {
    auto* c = static_cast<MqttClient*>(self);
    const QString topic = QString::fromUtf8(m->topic);
    const QByteArray payload(static_cast<const char*>(m->payload), m->payloadlen);
    QMetaObject::invokeMethod(
        c, [c, topic, payload] { emit c->messageReceived(topic, payload); }, Qt::QueuedConnection);
}

void MqttClient::onPublish(mosquitto*, void* self, int mid) {
    auto* c = static_cast<MqttClient*>(self);
    {
        std::lock_guard lock(c->mutex_);
        c->published_.insert(mid);
        if (c->published_.size() > 1000)
            c->published_.erase(c->published_.begin());
    }
    c->publishedCv_.notify_all();
}

} // namespace waymark::vda5050
