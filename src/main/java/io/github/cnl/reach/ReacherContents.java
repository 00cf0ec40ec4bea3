package io.github.cnl.reach;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerState;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.arm.JointLimits;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * A {@link Reacher} as the parts of a learner file ({@link LearnerFile.Contents} of kind
 * {@value ReacherFile#KIND}) and back, every part checked on the way back: the settings' entries
 * {@code joints}, {@code taskDimension}, {@code jacobians} ({@code CONTEXTS} or {@code SAMPLES}) and
 * the components of {@link FitSettings} ({@code fit.*}), {@link ReachSettings} ({@code reach.*})
 * and, with a forward model, {@link ForwardModel.Settings} ({@code forward.*}), each by
 * {@link RecordEntries}; the learners {@value #FORWARD} (with the Jacobians from the contexts) and
 * {@value #INVERSE} (when it has one); the tables {@value #SAMPLES} (columns q1..qn, x1..xd, one row
 * per situation in the order learnt) and {@value #LIMITS} (columns lower, upper, one row per joint,
 * when it has limits). A refusal is an {@link IllegalArgumentException} whose message names the
 * part (such as {@code settings.reach.damping} or {@code tables.samples row 3, column x2}) and its
 * accepted range.
 */
final class ReacherContents {

    /** The name of the forward model's learner. */
    static final String FORWARD = "forward";
    /** The name of the inverse learner. */
    static final String INVERSE = "inverse";
    /** The name of the table of the situations learnt. */
    static final String SAMPLES = "samples";
    /** The name of the table of the joint limits. */
    static final String LIMITS = "limits";

    private static final String JOINTS = "joints";
    private static final String DIMENSION = "taskDimension";
    private static final String JACOBIANS = "jacobians";
    private static final List<String> LIMIT_COLUMNS = List.of("lower", "upper");

    private ReacherContents() {
    }

    /**
     * @param reacher a reacher
     * @param task its task's description entries
     * @return what its file holds
     */
    static LearnerFile.Contents of(Reacher reacher, Map<String, String> task) {
        int n = reacher.joints();
        int d = reacher.taskDimension();
        Map<String, String> settings = new LinkedHashMap<>();
        settings.put(JOINTS, Integer.toString(n));
        settings.put(DIMENSION, Integer.toString(d));
        settings.put(JACOBIANS, reacher.jacobianSource().name());
        settings.putAll(RecordEntries.write("fit", reacher.fitSettings()));
        settings.putAll(RecordEntries.write("reach", reacher.reachSettings()));
        Map<String, LearnerState> learners = new LinkedHashMap<>();
        reacher.forwardModel().ifPresent(f -> {
            settings.putAll(RecordEntries.write(FORWARD, f.settings()));
            learners.put(FORWARD, f.exportState());
        });
        reacher.inverseLearner().ifPresent(i -> learners.put(INVERSE, i.exportState()));
        SampleStore store = reacher.store();
        double[][] rows = new double[store.size()][];
        for (int i = 0; i < rows.length; i++) {
            double[] row = Arrays.copyOf(store.posture(i), n + d);
            System.arraycopy(store.position(i), 0, row, n, d);
            rows[i] = row;
        }
        Map<String, LearnerFile.Table> tables = new LinkedHashMap<>();
        tables.put(SAMPLES, new LearnerFile.Table(sampleColumns(n, d), rows));
        reacher.limits().ifPresent(l -> {
            double[][] limits = new double[n][];
            for (int j = 0; j < n; j++) {
                limits[j] = new double[] {l.lower(j), l.upper(j)};
            }
            tables.put(LIMITS, new LearnerFile.Table(LIMIT_COLUMNS, limits));
        });
        return new LearnerFile.Contents(ReacherFile.KIND, null, task, settings, learners, tables);
    }

    /**
     * @param contents a reacher's file contents, of kind {@value ReacherFile#KIND}
     * @return the reacher they hold, which answers and learns as the saved one would have
     * @throws IllegalArgumentException naming the first part out of its range
     */
    static Reacher reacher(LearnerFile.Contents contents) {
        Map<String, String> settings = new TreeMap<>(contents.settings());
        int n = count(settings, JOINTS, LearnerConfig.MAX_PERCEPTIONS);
        int d = count(settings, DIMENSION, LearnerConfig.MAX_PERCEPTIONS);
        Reacher.JacobianSource source = source(settings.remove(JACOBIANS));
        FitSettings fit = RecordEntries.read(FitSettings.class, "fit", settings, "settings");
        ReachSettings reach = RecordEntries.read(ReachSettings.class, "reach", settings, "settings");
        ForwardModel.Settings forwardSettings = source == Reacher.JacobianSource.CONTEXTS
                ? RecordEntries.read(ForwardModel.Settings.class, FORWARD, settings, "settings") : null;
        if (!settings.isEmpty()) {
            throw new IllegalArgumentException("settings." + settings.keySet().iterator().next() + " is not a setting"
                    + " of a reacher" + (source != Reacher.JacobianSource.CONTEXTS ? " whose Jacobians come from its"
                    + " samples" : "") + "; its settings are " + JOINTS + ", " + DIMENSION + ", " + JACOBIANS
                    + ", fit.*, reach.* and, with Jacobians from the contexts, forward.*");
        }
        Map<String, LearnerState> learners = new TreeMap<>(contents.learners());
        ForwardModel forward = null;
        if (forwardSettings != null) {
            ContextLearner learner = learner(learners, FORWARD, n, d);
            forward = new ForwardModel(forwardSettings, learner);
        }
        InverseLearner inverse = null;
        if (learners.containsKey(INVERSE)) {
            if (n < 2) {
                throw new IllegalArgumentException("learners." + INVERSE + ": an inverse learner needs >= 2 joints,"
                        + " the reacher has " + n);
            }
            inverse = new InverseLearner(n, learner(learners, INVERSE, d + n - 1, 1));
        }
        if (!learners.isEmpty()) {
            throw new IllegalArgumentException("learners." + learners.keySet().iterator().next() + " is not a learner"
                    + " of this reacher; its learners are " + (forward != null ? FORWARD + " and " : "")
                    + "optionally " + INVERSE);
        }
        Map<String, LearnerFile.Table> tables = new TreeMap<>(contents.tables());
        SampleStore store = samples(tables.remove(SAMPLES), n, d);
        JointLimits limits = limits(tables.remove(LIMITS), n);
        if (!tables.isEmpty()) {
            throw new IllegalArgumentException("tables." + tables.keySet().iterator().next() + " is not a table of a"
                    + " reacher; its tables are " + SAMPLES + " and optionally " + LIMITS);
        }
        return new Reacher(store, forward, inverse, fit, reach, limits, source);
    }

    private static List<String> sampleColumns(int n, int d) {
        List<String> columns = new ArrayList<>(n + d);
        for (int j = 1; j <= n; j++) {
            columns.add("q" + j);
        }
        for (int c = 1; c <= d; c++) {
            columns.add("x" + c);
        }
        return columns;
    }

    private static int count(Map<String, String> settings, String key, int max) {
        String text = settings.remove(key);
        if (text == null) {
            throw new IllegalArgumentException("settings." + key + " is missing");
        }
        int v;
        try {
            v = Integer.parseInt(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("settings." + key + " must be an integer in [1, " + max + "], got \""
                    + text + "\"", e);
        }
        if (v < 1 || v > max) {
            throw new IllegalArgumentException("settings." + key + " must be in [1, " + max + "], got " + v);
        }
        return v;
    }

    private static Reacher.JacobianSource source(String text) {
        if (text == null) {
            throw new IllegalArgumentException("settings." + JACOBIANS + " is missing");
        }
        for (Reacher.JacobianSource s : Reacher.JacobianSource.values()) {
            if (s.name().equals(text)) {
                return s;
            }
        }
        throw new IllegalArgumentException("settings." + JACOBIANS + " must be one of "
                + Arrays.toString(Reacher.JacobianSource.values()) + ", got \"" + text + "\"");
    }

    private static ContextLearner learner(Map<String, LearnerState> learners, String name, int perceptions,
            int outputs) {
        LearnerState state = learners.remove(name);
        if (state == null) {
            throw new IllegalArgumentException("learners." + name + " is missing");
        }
        if (state.config().perceptions() != perceptions || state.config().outputs() != outputs) {
            throw new IllegalArgumentException("learners." + name + " must have " + perceptions + " perceptions and "
                    + outputs + " outputs for this reacher, got " + state.config().perceptions() + " and "
                    + state.config().outputs());
        }
        try {
            return ContextLearner.fromState(state);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("learners." + name + ": " + e.getMessage(), e);
        }
    }

    private static SampleStore samples(LearnerFile.Table table, int n, int d) {
        if (table == null) {
            throw new IllegalArgumentException("tables." + SAMPLES + " is missing");
        }
        List<String> columns = sampleColumns(n, d);
        if (!table.columns().equals(columns)) {
            throw new IllegalArgumentException("tables." + SAMPLES + " must have the columns " + columns
                    + " (n = " + n + " joints, d = " + d + " coordinates), got " + table.columns());
        }
        SampleStore store = new SampleStore(n, d);
        double[] posture = new double[n];
        double[] position = new double[d];
        for (int r = 0; r < table.rowCount(); r++) {
            for (int c = 0; c < n + d; c++) {
                double v = table.value(r, c);
                if (!Double.isFinite(v)) {
                    throw new IllegalArgumentException("tables." + SAMPLES + " row " + r + ", column " + columns.get(c)
                            + " must be finite, got " + v);
                }
                if (c < n) {
                    posture[c] = v;
                } else {
                    position[c - n] = v;
                }
            }
            store.learn(posture, position);
        }
        return store;
    }

    private static JointLimits limits(LearnerFile.Table table, int n) {
        if (table == null) {
            return null;
        }
        if (!table.columns().equals(LIMIT_COLUMNS) || table.rowCount() != n) {
            throw new IllegalArgumentException("tables." + LIMITS + " must have the columns " + LIMIT_COLUMNS + " and "
                    + n + " rows (one per joint), got " + table.columns() + " and " + table.rowCount() + " rows");
        }
        try {
            return new JointLimits(table.column("lower"), table.column("upper"));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("tables." + LIMITS + ": " + e.getMessage(), e);
        }
    }
}
