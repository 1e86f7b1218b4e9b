#pragma once

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QStringList>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <set>

struct mosquitto;
struct mosquitto_message;

namespace waymark::vda5050 {

// Where and how to reach the broker.
struct MqttOptions {
    QString host = QStringLiteral("127.0.0.1");
    int port = 1883;
    QString clientId;
    QString username, password; // empty: anonymous
    bool tls = false;
    QString caFile;      // with tls: the authority that signed the broker's certificate
    int keepaliveS = 15; // the spec's heartbeat (§6.14)
};

// An MQTT client over libmosquitto: its network thread keeps the connection, reconnects after a
// loss (1 s, backing off to 10 s) and subscribes again; what it hears arrives as Qt signals in
// the thread that owns this object.
class MqttClient : public QObject {
    Q_OBJECT
  public:
    explicit MqttClient(MqttOptions options, QObject* parent = nullptr);
    ~MqttClient() override;

    // The last will the broker publishes if this client vanishes; set before start().
    void setWill(const QString& topic, const QByteArray& payload, int qos, bool retain);
    // Topics to subscribe on every connection; set before start().
    void setSubscriptions(const QStringList& topics) { subscriptions_ = topics; }
    // Starts connecting (in the background); false with `error` when it cannot even begin
    // (bad options, TLS files unreadable).
    bool start(QString& error);
    // Publishes now if connected; false when not (VDA 5050 messages are current state: the
    // bridge publishes again on reconnection rather than queueing stale ones).
    bool publish(const QString& topic, const QByteArray& payload, int qos, bool retain);
    // Publishes `payload` with QoS 1, waits (at most 2 s) until the broker has it, then
    // disconnects cleanly (no last will) and stops the network thread.
    void finish(const QString& topic, const QByteArray& payload, bool retain);
    bool isConnected() const { return connected_; }

  signals:
    void connected();
    void disconnected(const QString& reason);
    void messageReceived(const QString& topic, const QByteArray& payload);

  private:
    static void onConnect(mosquitto*, void* self, int rc);
    static void onDisconnect(mosquitto*, void* self, int rc);
    static void onMessage(mosquitto*, void* self, const mosquitto_message* m);
    static void onPublish(mosquitto*, void* self, int mid);

    MqttOptions options_;
    mosquitto* mosq_ = nullptr;
    QStringList subscriptions_;
    std::atomic<bool> connected_{false};
    bool started_ = false;
    std::mutex mutex_; // guards published_
    std::condition_variable publishedCv_;
    std::set<int> published_;
};

} // namespace waymark::vda5050
