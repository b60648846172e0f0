package org.netconsole.app.gui;

import java.awt.Component;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;
import javax.swing.JFileChooser;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JRadioButtonMenuItem;
import org.netconsole.app.session.SessionCommand;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.app.session.Settings;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.MapException;
import org.netconsole.maps.MapLibrary;

/**
 * View > Map: the maps the library lists (read off the EDT), No map, and Open map sidecar. The map
 * under the walk is the session document's choice: picking one is an undoable edit once it has
 * loaded, and undo / redo bring the previous map back (decoded images of the last few maps are
 * kept, so that is instant). Images are decoded in background tasks. EDT only.
 */
final class MapPresenter {
    private static final int CACHED = 3;

    private final JMenu menu = new JMenu("Map");
    private final UiAction noMap;
    private final UiAction openSidecar;
    private final SessionDocument doc;
    private final Settings settings;
    private final NetworkView network;
    private final TrajectoryView trajectory;
    private final StatusBar status;
    private final TaskStrip tasks;
    private final Component parent;
    private final Map<String, MapBackdrop> cache = new LinkedHashMap<>(4, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<String, MapBackdrop> e) {
            return size() > CACHED;
        }
    };
    private String shown = "";
    private final Map<String, JRadioButtonMenuItem> items = new LinkedHashMap<>();
    private javax.swing.ButtonGroup group = new javax.swing.ButtonGroup();

    MapPresenter(
            SessionDocument doc,
            Settings settings,
            NetworkView network,
            TrajectoryView trajectory,
            StatusBar status,
            TaskStrip tasks,
            Component parent) {
        this.doc = doc;
        this.settings = settings;
        this.network = network;
        this.trajectory = trajectory;
        this.status = status;
        this.tasks = tasks;
        this.parent = parent;
        noMap = UiAction.of("No map", () -> doc.chooseMap(""));
        openSidecar = UiAction.of("Open map sidecar (.map.json)...", this::chooseSidecar);
        // called on the EDT after every change of the document
        doc.addListener((d, c) -> {
            if (c.aspect() == SessionDocument.Aspect.MAP) {
                show(d.mapId());
            }
        });
        fillMenu(List.of(), null);
        listMaps();
    }

    JMenu menu() {
        return menu;
    }

    /** Lists the map library off the EDT (it reads the user folder and the bundled index), then fills the menu. */
    void listMaps() {
        new BackgroundTask<List<MapLibrary.Entry>>(
                        "Listing maps", p -> new MapLibrary(MapLibrary.defaultUserDir()).list())
                .onSuccess(list -> fillMenu(list, null))
                .onFailure(e -> fillMenu(List.of(), e.getMessage()))
                .start(null);
    }

    private void fillMenu(List<MapLibrary.Entry> maps, String problem) {
        menu.removeAll();
        items.clear();
        group = new javax.swing.ButtonGroup();
        JRadioButtonMenuItem none = UiAction.named(new JRadioButtonMenuItem(noMap), "map.none");
        group.add(none);
        items.put("", none);
        menu.add(none);
        for (MapLibrary.Entry en : maps) {
            JRadioButtonMenuItem item = new JRadioButtonMenuItem(
                    UiAction.of(en.name() + (en.bundled() ? " (bundled)" : ""), () -> choose(en.id())));
            item.setName("map." + en.id());
            group.add(item);
            items.put(en.id(), item);
            menu.add(item);
        }
        if (problem != null) {
            JMenuItem missing = new JMenuItem("(no bundled maps: " + problem + ")");
            missing.setEnabled(false);
            menu.add(missing);
        }
        menu.addSeparator();
        menu.add(new JMenuItem(openSidecar));
        markShown();
    }

    /**
     * The radio mark on the map under the views (the menu item's own selection would follow the click,
     * also when the map then fails to load); a map opened from a sidecar file marks no library entry.
     */
    private void markShown() {
        group.clearSelection();
        JRadioButtonMenuItem item = items.get(shown);
        if (item != null) {
            item.setSelected(true);
        }
    }

    private void chooseSidecar() {
        JFileChooser fc = new JFileChooser();
        if (fc.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION) {
            choose("file:" + fc.getSelectedFile().toPath());
        }
    }

    /** The operator picks map {@code id}: one undoable edit, once the map has loaded. */
    void choose(String id) {
        load(id, m -> doc.chooseMap(id));
    }

    /** The map saved from the last run (not an edit). */
    void restore(String id) {
        if (!id.isEmpty()) {
            load(id, m -> doc.apply(new SessionCommand.ChooseMap(doc.mapId(), id)));
        }
    }

    /** The first bundled map whose id contains {@code word} (the demo's), unless a map was chosen before. */
    void restoreBundled(String word) {
        if (!settings.map().isEmpty()) {
            return; // the operator chose a map; keep it
        }
        new BackgroundTask<List<String>>("Listing bundled maps", p -> MapLibrary.bundledIds())
                .onSuccess(ids ->
                        ids.stream().filter(i -> i.contains(word)).findFirst().ifPresent(this::restore))
                .onFailure(e -> {}) // no bundled maps in this build: the demo runs over the grid
                .start(null);
    }

    private void load(String id, Consumer<MapBackdrop> then) {
        MapBackdrop cached = cache.get(id);
        if (cached != null) {
            then.accept(cached);
            return;
        }
        new BackgroundTask<MapBackdrop>("Loading the map", p -> new MapBackdrop(read(id)))
                .onSuccess(m -> {
                    cache.put(id, m);
                    then.accept(m);
                })
                .onFailure(e -> {
                    status.error("cannot load the map: " + e.getMessage());
                    markShown(); // the mark goes back to the map still shown
                })
                .start(tasks);
    }

    /** Called on a worker thread. */
    private static GeoMap read(String id) throws MapException {
        return id.startsWith("file:")
                ? MapLibrary.loadFile(Path.of(id.substring(5)))
                : new MapLibrary(MapLibrary.defaultUserDir()).load(id);
    }

    /** Puts the document's map under the network and the walk (loading it first when it is not cached). */
    private void show(String id) {
        if (id.equals(shown)) {
            return;
        }
        if (id.isEmpty()) {
            set(null, id);
        } else if (cache.containsKey(id)) {
            set(cache.get(id), id);
        } else {
            load(id, m -> {
                if (doc.mapId().equals(id)) {
                    set(m, id);
                }
            });
        }
    }

    private void set(MapBackdrop m, String id) {
        shown = id;
        markShown();
        network.setMap(m);
        trajectory.setMap(m);
        settings.setMap(id);
        status.setMessage(
                m == null
                        ? "no map"
                        : "map: " + m.name()
                                + (m.map().definition().hasAnchor() ? " (georeferenced)" : " (local metres only)"));
    }
}
