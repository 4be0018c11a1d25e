// SpyTypes: checks, without a display, what lcm-spy would decode: builds
// lcm-spy's own type database (lcm.spy.LCMTypeDatabase, which scans the class
// path as Spy does) and looks up every hibre type by its fingerprint.
// Prints "lcm-spy decodes N of M hibre types" and exits 1 when one is missing.
import java.io.File;
import java.util.ArrayList;
import java.util.List;
import java.util.jar.JarFile;

public class SpyTypes {
  public static void main(String[] args) throws Exception {
    lcm.spy.LCMTypeDatabase db = new lcm.spy.LCMTypeDatabase();
    List<String> missing = new ArrayList<>();
    int total = 0;
    try (JarFile jar = new JarFile(new File(args[0]))) {
      for (var e : java.util.Collections.list(jar.entries())) {
        String n = e.getName();
        if (!n.startsWith("hibre/") || !n.endsWith(".class") || n.contains("$")) continue;
        Class<?> c = Class.forName(n.replace('/', '.').replace(".class", ""));
        long fp = c.getField("LCM_FINGERPRINT").getLong(null);
        ++total;
        if (db.getClassByFingerprint(fp) != c) missing.add(c.getName());
      }
    }
    System.out.println("lcm-spy decodes " + (total - missing.size()) + " of " + total + " hibre types"
        + (missing.isEmpty() ? "" : "; missing: " + String.join(", ", missing)));
    System.exit(missing.isEmpty() && total > 0 ? 0 : 1);
  }
}
