// Drives the real lcm-spy window the way a user does, under Xvfb:
//   1. starts lcm.spy.Spy (the class tools/helmsman-spy runs) on an LCM URL,
//   2. replays a real run log's events onto that URL, over and over,
//   3. waits for the WORLD_STATE row, decoded as helmsman.world_state_t,
//   4. double-clicks it with java.awt.Robot: the message view (ObjectPanel)
//      opens and shows a decoded world_state_t,
//   5. clicks a field's sparkline: the detailed chart (jchart2d) opens and
//      receives points.
// Fails (exit 1) on any step that does not happen within its deadline, on
// any uncaught exception and on any line with "Exception" or "Error" that
// anything printed on stderr. Run in source-file mode:
//   java -cp "$(tools/helmsman-spy --classpath)" SpyViewCheck.java --lcm-url URL --log run.lcmlog
import java.awt.Component;
import java.awt.Container;
import java.awt.Point;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.lang.reflect.Field;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Supplier;
import javax.swing.JTable;
import javax.swing.SwingUtilities;

public class SpyViewCheck {
  static final String CHANNEL = "WORLD_STATE";
  static final String TYPE = "helmsman.world_state_t";
  static final long STEP_DEADLINE_MS = 60000;  // per step; a loaded CI machine is slow

  static final List<String> errorLines = Collections.synchronizedList(new ArrayList<>());
  static final List<Throwable> uncaught = Collections.synchronizedList(new ArrayList<>());

  static void say(String m) {
    System.out.println("spy_view_check: " + m);
  }

  static void fail(String m) {
    System.out.println("spy_view_check: FAILED: " + m);
    System.out.flush();
    Runtime.getRuntime().halt(1);
  }

  // stderr goes on to the terminal; lines naming an exception or error are kept.
  static class WatchedStderr extends OutputStream {
    final PrintStream out;
    final ByteArrayOutputStream line = new ByteArrayOutputStream();

    WatchedStderr(PrintStream out) { this.out = out; }

    @Override
    public synchronized void write(int b) {
      out.write(b);
      if (b == '\n') {
        String s = line.toString();
        if (s.contains("Exception") || s.contains("Error")) errorLines.add(s);
        line.reset();
      } else {
        line.write(b);
      }
    }

    @Override
    public void flush() { out.flush(); }
  }

  static <T> T onEdt(Callable<T> c) throws Exception {
    AtomicReference<T> r = new AtomicReference<>();
    AtomicReference<Exception> ex = new AtomicReference<>();
    SwingUtilities.invokeAndWait(() -> {
      try {
        r.set(c.call());
      } catch (Exception e) {
        ex.set(e);
      }
    });
    if (ex.get() != null) throw ex.get();
    return r.get();
  }

  // Polls `c` on the event thread until it returns non-null.
  static <T> T await(String what, Callable<T> c) throws Exception {
    return await(() -> what, c);
  }

  static <T> T await(Supplier<String> what, Callable<T> c) throws Exception {
    long end = System.currentTimeMillis() + STEP_DEADLINE_MS;
    while (System.currentTimeMillis() < end) {
      checkErrors();
      T v = onEdt(c);
      if (v != null) return v;
      Thread.sleep(100);
    }
    fail("timed out waiting for " + what.get());
    return null;
  }

  static void checkErrors() {
    if (!uncaught.isEmpty()) fail("uncaught exception: " + uncaught.get(0));
    if (!errorLines.isEmpty()) fail("stderr: " + errorLines.get(0));
  }

  static <T extends Component> T find(Container c, Class<T> cls) {
    if (cls.isInstance(c)) return cls.cast(c);
    for (Component k : c.getComponents()) {
      if (k instanceof Container) {
        T f = find((Container) k, cls);
        if (f != null) return f;
      }
    }
    return null;
  }

  static Component findByName(Container c, String className) {
    for (Class<?> k = c.getClass(); k != null; k = k.getSuperclass())
      if (k.getName().equals(className)) return c;
    for (Component k : c.getComponents()) {
      if (k instanceof Container) {
        Component f = findByName((Container) k, className);
        if (f != null) return f;
      }
    }
    return null;
  }

  static Object field(Object o, String name) throws Exception {
    for (Class<?> k = o.getClass(); k != null; k = k.getSuperclass()) {
      try {
        Field f = k.getDeclaredField(name);
        f.setAccessible(true);
        return f.get(o);
      } catch (NoSuchFieldException e) {
        // look in the superclass
      }
    }
    throw new NoSuchFieldException(o.getClass().getName() + "." + name);
  }

  static int intField(Object o, String name) throws Exception { return (Integer) field(o, name); }

  static void click(Robot robot, Point p, int count) {
    robot.mouseMove(p.x, p.y);
    robot.delay(100);
    for (int i = 0; i < count; i++) {
      robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
      robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
    }
    robot.waitForIdle();
  }

  static Window windowWith(String className) {
    for (Window w : Window.getWindows()) {
      if (w.isShowing() && findByName(w, className) != null) return w;
    }
    return null;
  }

  public static void main(String[] args) throws Exception {
    String url = null, log = null;
    for (int i = 0; i + 1 < args.length; i += 2) {
      if (args[i].equals("--lcm-url")) url = args[i + 1];
      else if (args[i].equals("--log")) log = args[i + 1];
    }
    if (url == null || log == null) {
      System.out.println("usage: SpyViewCheck --lcm-url URL --log RUN.lcmlog");
      System.exit(2);
    }
    System.setErr(new PrintStream(new WatchedStderr(System.err), true));
    Thread.setDefaultUncaughtExceptionHandler((t, e) -> {
      uncaught.add(e);
      System.out.println("spy_view_check: uncaught exception in thread " + t.getName() + ":");
      e.printStackTrace(System.out);
    });

    // The run's messages, as recorded.
    List<lcm.logging.Log.Event> events = new ArrayList<>();
    lcm.logging.Log in = new lcm.logging.Log(log, "r");
    try {
      while (true) events.add(in.readNext());
    } catch (IOException end) {
      // end of the log
    }
    in.close();
    long states = events.stream().filter(e -> e.channel.equals(CHANNEL)).count();
    if (states == 0) fail(log + " has no " + CHANNEL + " event");
    say("read " + events.size() + " events (" + states + " " + CHANNEL + ") from " + new File(log).getName());

    lcm.spy.Spy.main(new String[] {"--lcm-url=" + url});

    // Replays the log until the end of the check, as a running simulation would publish.
    lcm.lcm.LCM bus = new lcm.lcm.LCM(url);
    AtomicBoolean stop = new AtomicBoolean(false);
    Thread player = new Thread(() -> {
      try {
        while (!stop.get()) {
          for (lcm.logging.Log.Event e : events) {
            if (stop.get()) break;
            bus.publish(e.channel, e.data, 0, e.data.length);
            if (e.channel.equals(CHANNEL)) Thread.sleep(20);
          }
        }
      } catch (Exception e) {
        uncaught.add(e);
      }
    }, "log-player");
    player.setDaemon(true);
    player.start();

    Robot robot = new Robot();
    robot.setAutoDelay(40);

    // 3. the channel table lists WORLD_STATE, decoded by type
    JTable table = await("the lcm-spy window", () -> {
      for (Window w : Window.getWindows()) {
        if (w.isShowing()) {
          JTable t = find(w, JTable.class);
          if (t != null) return t;
        }
      }
      return null;
    });
    // Wait for every channel of the log, so that no new row moves WORLD_STATE's
    // row between finding it and clicking it.
    java.util.Set<String> channels = new java.util.TreeSet<>();
    for (lcm.logging.Log.Event e : events) channels.add(e.channel);
    await(() -> "all " + channels.size() + " channels of the log in the table", () -> {
      java.util.Set<String> listed = new java.util.HashSet<>();
      for (int r = 0; r < table.getRowCount(); r++)
        for (int c = 0; c < table.getColumnCount(); c++) listed.add(String.valueOf(table.getValueAt(r, c)));
      return listed.containsAll(channels) ? Boolean.TRUE : null;
    });
    AtomicReference<String> rows = new AtomicReference<>("");
    int row = await(() -> "a " + CHANNEL + " row of type " + TYPE + " (rows seen:" + rows.get() + ")", () -> {
      StringBuilder seen = new StringBuilder();
      for (int r = 0; r < table.getRowCount(); r++) {
        seen.append(" |");
        for (int c = 0; c < table.getColumnCount(); c++) seen.append(' ').append(table.getValueAt(r, c));
        boolean channel = false, type = false;
        for (int c = 0; c < table.getColumnCount(); c++) {
          Object v = table.getValueAt(r, c);
          if (v == null) continue;
          channel |= v.toString().equals(CHANNEL);
          type |= v.toString().equals(TYPE.substring(TYPE.lastIndexOf('.') + 1));  // the table shows the short name
        }
        if (channel && type) return r;
      }
      rows.set(seen.toString());
      return null;
    });
    say("channel table: " + CHANNEL + " decoded as " + TYPE + " (row " + row + " of " + table.getRowCount() + ")");

    // 4. double-click the row: the message view opens
    Point cell = onEdt(() -> {
      java.awt.Rectangle r = table.getCellRect(row, 0, true);
      table.scrollRectToVisible(r);
      Point p = new Point(r.x + r.width / 2, r.y + r.height / 2);
      SwingUtilities.convertPointToScreen(p, table);
      return p;
    });
    click(robot, cell, 2);
    Window viewer = await("the message view (lcm.spy.ObjectPanel) after the double-click", () -> windowWith("lcm.spy.ObjectPanel"));
    Component panel = onEdt(() -> findByName(viewer, "lcm.spy.ObjectPanel"));
    Object shown = await("a " + TYPE + " in the message view", () -> {
      Object o = field(panel, "o");
      return o != null && o.getClass().getName().equals(TYPE) ? o : null;
    });
    Object ships = field(shown, "ships");
    say("message view '" + onEdt(() -> ((javax.swing.JFrame) viewer).getTitle()) + "' shows " + TYPE + " tick "
        + field(shown, "tick") + " with " + java.lang.reflect.Array.getLength(ships) + " ships");

    // 5. click a sparkline (a numeric field's small chart): the detailed chart opens
    Point spark = await("a drawn sparkline in the message view", () -> {
      Collection<?> visible = (Collection<?>) field(panel, "visibleSparklines");
      int drawn = intField(panel, "currentDrawNumber");
      Object pick = null;
      for (Object s : visible) {
        if (intField(s, "lastDrawNumber") != drawn || intField(s, "ymax") <= intField(s, "ymin")) continue;
        if (pick == null || String.valueOf(field(s, "name")).endsWith("tick")) pick = s;
      }
      if (pick == null) return null;
      Point p = new Point((intField(pick, "xmin") + intField(pick, "xmax")) / 2,
                          (intField(pick, "ymin") + intField(pick, "ymax")) / 2);
      if (!((javax.swing.JComponent) panel).getVisibleRect().contains(p)) return null;
      say("sparkline of '" + field(pick, "name") + "'");
      SwingUtilities.convertPointToScreen(p, panel);
      return p;
    });
    click(robot, spark, 1);
    Window chart = await("the detailed chart (info.monitorenter.gui.chart.Chart2D) after the click",
                         () -> windowWith("info.monitorenter.gui.chart.Chart2D"));
    // Chart2D.getTraces() and ITrace2D.getSize() by reflection: this file
    // compiles without jchart2d, so that the check also runs (and fails
    // clearly) when jchart2d is missing from the class path.
    Component chart2d = onEdt(() -> findByName(chart, "info.monitorenter.gui.chart.Chart2D"));
    Collection<?> traces = (Collection<?>) chart2d.getClass().getMethod("getTraces").invoke(chart2d);
    int points = await("points in the detailed chart", () -> {
      int n = 0;
      for (Object t : traces) {
        java.lang.reflect.Method size = Class.forName("info.monitorenter.gui.chart.ITrace2D").getMethod("getSize");
        n += (Integer) size.invoke(t);
      }
      return n >= 10 ? n : null;
    });
    say("detailed chart: " + traces.size() + " trace(s), " + points + " points and growing");

    // Let the views draw a few more updates, then stop.
    Thread.sleep(1000);
    onEdt(() -> null);
    stop.set(true);
    player.join(5000);
    checkErrors();
    say("PASSED: message view and chart opened, no exception");
    System.out.flush();
    Runtime.getRuntime().halt(0);
  }
}
