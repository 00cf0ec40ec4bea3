package io.github.cnl.figures;

import io.github.cnl.experiment.Columns;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * What a comparison's figures say about its protocol (the task and the goals), read from the
 * {@code plan.txt} beside {@code compare.csv}: its {@code key=value} lines, by key, so that this
 * package needs no experiment class. A file without a plan gives an empty description.
 *
 * @param settings the plan's values by key (e.g. {@code task=planar}, {@code exploit=200},
 *     {@code goals=area})
 */
public record ComparisonProtocol(Map<String, String> settings) {

    /** The plan's file name. */
    static final String PLAN_FILE = "plan.txt";

    /**
     * Copies the settings.
     *
     * @param settings the plan's values by key
     */
    public ComparisonProtocol {
        settings = Map.copyOf(settings);
    }

    /**
     * {@return the protocol of the plan beside it, or an empty one when there is none}
     *
     * @param compareCsv a comparison's rows file
     * @throws IOException if the plan exists but cannot be read
     */
    public static ComparisonProtocol beside(Path compareCsv) throws IOException {
        Objects.requireNonNull(compareCsv, "compareCsv");
        Path plan = compareCsv.toAbsolutePath().resolveSibling(PLAN_FILE);
        Map<String, String> values = new LinkedHashMap<>();
        if (Files.isRegularFile(plan)) {
            for (String line : Files.readAllLines(plan, StandardCharsets.UTF_8)) {
                int eq = line.indexOf('=');
                if (!line.startsWith("#") && eq > 0) {
                    values.put(line.substring(0, eq).trim(), line.substring(eq + 1).trim());
                }
            }
        }
        return new ComparisonProtocol(values);
    }

    /**
     * {@return e.g. "planar arm, 1000 learning situations, 200 goals uniform over the reachable
     *     area", with only the parts known}
     *
     * @param train the learning situations shown, or 0 to leave them out (a figure whose x axis
     *     is the learning situations, or a file that does not record them)
     */
    public String describe(double train) {
        List<String> parts = new ArrayList<>();
        String task = settings.get("task");
        if (task != null) {
            parts.add(switch (task) {
                case "planar" -> "planar arm";
                case "spatial" -> "3-D arm";
                case "urdf" -> robot();
                default -> task + " task";
            });
        }
        if (train > 0) {
            parts.add(Columns.number(train) + " learning situations");
        }
        String goals = settings.get("goals");
        String count = settings.getOrDefault("exploit", "");
        String spread = goals == null ? "" : "urdf".equals(task) ? " from postures uniform in the joint limits"
                : switch (goals) {
            case "area" -> "spatial".equals(task) ? " uniform in the reachable volume"
                    : " uniform over the reachable area";
            case "radius" -> " uniform in radius";
            default -> " (" + goals + ")";
        };
        if (!count.isEmpty() || goals != null) {
            parts.add((count.isEmpty() ? "" : count + " ") + "goals" + spread);
        }
        return String.join(", ", parts);
    }

    /**
     * @return "panda robot" for {@code urdf=panda}, the file's name without {@code .urdf} for a
     *     path, with "(tip LINK)" after it when the plan names a tip; "robot" when it names no robot
     */
    private String robot() {
        String urdf = settings.getOrDefault("urdf", "").trim();
        String name = urdf;
        int slash = Math.max(urdf.lastIndexOf('/'), urdf.lastIndexOf('\\'));
        if (slash >= 0) {
            name = urdf.substring(slash + 1);
        }
        if (name.toLowerCase(java.util.Locale.ROOT).endsWith(".urdf")) {
            name = name.substring(0, name.length() - ".urdf".length());
        }
        String tip = settings.getOrDefault("tip", "").trim();
        return (name.isEmpty() ? "robot" : name + " robot") + (tip.isEmpty() ? "" : " (tip " + tip + ")");
    }
}
