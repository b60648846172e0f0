package org.netconsole.app.gateway;

import static org.awaitility.Awaitility.await;

import java.io.IOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.AfterEach;
import org.netconsole.link.sf.SfVersion;

/** What the gateway tests share: a log, things to close after each test, a started gateway, clients. */
abstract class GatewayFixture {
    static final Duration WAIT = Duration.ofSeconds(15);

    final List<String> log = new CopyOnWriteArrayList<>();
    final List<AutoCloseable> open = new ArrayList<>();

    @AfterEach
    void closeAll() throws Exception {
        for (int i = open.size() - 1; i >= 0; i--) {
            open.get(i).close();
        }
    }

    /** Started, with no serial transport, logging to {@link #log}, closed after the test. */
    Gateway gateway(GatewayConfig cfg) throws IOException {
        Gateway g = new Gateway(cfg, null, log::add);
        g.start();
        open.add(g);
        return g;
    }

    RawSfClient client(Gateway g, SfVersion v) throws IOException {
        int before = g.status().clients().size();
        RawSfClient c = new RawSfClient(g.port(v));
        open.add(c);
        await("client registered").atMost(WAIT).until(() -> g.status().clients().size() > before);
        return c;
    }

    static void feed(Gateway g, byte[] bytes) {
        g.onBytes(bytes, 0, bytes.length, 1_000_000L);
    }
}
