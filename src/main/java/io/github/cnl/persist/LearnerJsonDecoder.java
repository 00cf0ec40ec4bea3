package io.github.cnl.persist;

import io.github.cnl.core.ContextState;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerOption;
import io.github.cnl.core.LearnerOptions;
import io.github.cnl.core.LearnerState;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.PerceptionRanges;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.core.model.ArtificialSpread;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Turns one learner object of a learner file into a {@link LearnerState}, checking in this order:
 * the configuration, the number of perceptions the caller expects, then every other part (margins,
 * output scales and one row of coefficients per output). The validation of the core's records is
 * reused and reported as corruption.
 */
final class LearnerJsonDecoder {

    /** The format of the arm sidecar of cnl's development, never released. */
    static final String SIDECAR_FORMAT = "cnl-arm";

    private LearnerJsonDecoder() {
    }

    /**
     * @param o the learner object
     * @param expectedPerceptions the number of perceptions required, or 0 for any
     * @return the state
     * @throws InvalidLearnerFileException if the learner is refused; the message says why
     */
    static LearnerState learner(JsonObject o, int expectedPerceptions)
            throws InvalidLearnerFileException {
        LearnerConfig config = config(o.object("config"));
        if (expectedPerceptions > 0 && config.perceptions() != expectedPerceptions) {
            throw new InvalidLearnerFileException(Reason.WRONG_PERCEPTIONS, o.file() + " holds a learner of "
                    + config.perceptions() + " perceptions; expected " + expectedPerceptions, null);
        }
        long nextContextId = o.nonNegativeLong("nextContextId");
        long[] random = o.longs("random");
        try {
            SeededRandom.fromState(random);
        } catch (IllegalArgumentException e) {
            throw o.corrupted(o.path("random") + ": " + e.getMessage(), e);
        }
        JsonObject scales = o.object("scales");
        double[] perceptionMin = scales.doubles("perceptionMin");
        double[] perceptionMax = scales.doubles("perceptionMax");
        double[] outputMin = scales.doubles("outputMin");
        double[] outputMax = scales.doubles("outputMax");
        double[] referenceSpans = scales.doubles("referenceSpans");
        scales.requireNoOtherFields();
        LearnerStatistics statistics = statistics(o.object("statistics"));
        double[] lastPerceptions = o.has("lastPerceptions") ? o.doubles("lastPerceptions") : new double[0];
        List<ContextState> contexts = new ArrayList<>();
        for (JsonObject c : o.objects("contexts")) {
            contexts.add(context(c));
        }
        o.requireNoOtherFields();
        try {
            return new LearnerState(config, nextContextId, random, perceptionMin, perceptionMax, outputMin, outputMax,
                    referenceSpans, statistics, contexts, lastPerceptions);
        } catch (IllegalArgumentException e) {
            throw o.corrupted((o.where().equals("(root)") ? "" : o.where() + ": ") + e.getMessage(), e);
        }
    }

    /**
     * Checks the {@code "format"} and {@code "version"} fields of a learner file. The formats of cnl's
     * development that were never released (version 1 of the learner file, the arm sidecar
     * {@value #SIDECAR_FORMAT}) are refused as such.
     *
     * @param root the root object
     * @param format the expected format name
     * @param version the version this cnl reads
     * @throws InvalidLearnerFileException if the format is missing or another, or the version another
     */
    static void checkFormat(JsonObject root, String format, int version) throws InvalidLearnerFileException {
        String kind = "a cnl file of format \"" + format + "\"";
        if (!root.has("format")) {
            throw new InvalidLearnerFileException(Reason.NOT_A_CNL_FILE,
                    root.file() + " is not " + kind + ": it has no \"format\" field", null);
        }
        String actual;
        try {
            actual = root.string("format");
        } catch (InvalidLearnerFileException e) {
            throw new InvalidLearnerFileException(Reason.NOT_A_CNL_FILE,
                    root.file() + " is not " + kind + ": its \"format\" is not a string", e);
        }
        if (actual.equals(SIDECAR_FORMAT)) {
            throw new InvalidLearnerFileException(Reason.UNSUPPORTED_VERSION, root.file() + " is an arm sidecar"
                    + " (format \"" + SIDECAR_FORMAT + "\"), a format of cnl's development that was never released;"
                    + " a model is one learner file (format \"" + format + "\", version " + version + ", its task"
                    + " inside): train and save it again", null);
        }
        if (!actual.equals(format)) {
            throw new InvalidLearnerFileException(Reason.NOT_A_CNL_FILE,
                    root.file() + " is not " + kind + ": its \"format\" is \"" + actual + "\"", null);
        }
        int actualVersion = root.intValue("version");
        if (actualVersion == 1) {
            throw new InvalidLearnerFileException(Reason.UNSUPPORTED_VERSION, root.file() + " has format version 1,"
                    + " a format of cnl's development that was never released; this cnl reads version " + version
                    + ": train and save the learner again", null);
        }
        if (actualVersion != version) {
            throw new InvalidLearnerFileException(Reason.UNSUPPORTED_VERSION, root.file() + " has format version "
                    + actualVersion + "; this cnl reads version " + version, null);
        }
    }

    private static LearnerConfig config(JsonObject c) throws InvalidLearnerFileException {
        int perceptions = c.intValue("perceptions");
        int outputs = c.intValue("outputs");
        double[] errorMargins = c.doubles("errorMargins");
        // the fields in the file's order: the options always written, the seed, the ranges, the others
        Map<LearnerOption<?>, Object> options = new HashMap<>();
        for (LearnerOption<?> option : LearnerOptions.SCALARS) {
            if (option.alwaysWritten()) {
                options.put(option, field(c, option));
            }
        }
        long seed = c.longValue("seed");
        PerceptionRanges ranges = c.has("perceptionRanges") ? ranges(c.object("perceptionRanges"))
                : null;
        for (LearnerOption<?> option : LearnerOptions.SCALARS) {
            if (!option.alwaysWritten()) {
                options.put(option, c.has(option.name()) ? field(c, option) : option.defaultValue());
            }
        }
        c.requireNoOtherFields();
        try {
            LearnerConfig.Builder b = LearnerConfig.ofShape(perceptions, outputs, errorMargins, seed, ranges)
                    .toBuilder();
            for (LearnerOption<?> option : LearnerOptions.SCALARS) {
                b = option.setValue(b, options.get(option));
            }
            return b.build();
        } catch (IllegalArgumentException e) {
            throw c.corrupted(c.where() + ": " + e.getMessage(), e);
        }
    }

    /**
     * @param c the configuration's object
     * @param option an option of the configuration, whose field {@code c} holds
     * @return the field's value: a decimal, an integer or the constant it names, by the option's type
     * @throws InvalidLearnerFileException if the field is missing or not of the option's type
     */
    private static Object field(JsonObject c, LearnerOption<?> option) throws InvalidLearnerFileException {
        Class<?> type = option.type();
        String name = option.name();
        if (type == Double.class) {
            return c.doubleValue(name);
        }
        if (type == Integer.class) {
            return c.intValue(name);
        }
        if (type.isEnum()) {
            String text = c.string(name);
            for (Object constant : type.getEnumConstants()) {
                if (((Enum<?>) constant).name().equals(text)) {
                    return constant;
                }
            }
            throw c.corrupted(c.path(name) + " must be one of " + Arrays.toString(type.getEnumConstants())
                    + ", got \"" + text + "\"", null);
        }
        throw new IllegalStateException("learner option " + name + " of type " + type.getSimpleName()
                + " has no field form");
    }

    /** The optional fixed perception ranges of a configuration: {@code {"min": [..], "max": [..]}}. */
    private static PerceptionRanges ranges(JsonObject r) throws InvalidLearnerFileException {
        double[] min = r.doubles("min");
        double[] max = r.doubles("max");
        r.requireNoOtherFields();
        try {
            return new PerceptionRanges(min, max);
        } catch (IllegalArgumentException e) {
            throw r.corrupted(r.where() + ": " + e.getMessage(), e);
        }
    }

    private static LearnerStatistics statistics(JsonObject s) throws InvalidLearnerFileException {
        LearnerStatistics statistics = new LearnerStatistics(
                s.nonNegativeLong("learningCycles"),
                nonNegativeInt(s, "contextsAlive"),
                s.nonNegativeLong("contextsCreated"),
                s.nonNegativeLong("contextsDestroyed"),
                s.nonNegativeLong("extensions"),
                s.nonNegativeLong("goodPredictions"),
                s.nonNegativeLong("badPredictions"),
                s.nonNegativeLong("endogenousProposed"),
                s.nonNegativeLong("endogenousKept"),
                s.nonNegativeLong("neighborhoodSizeSum"),
                s.nonNegativeLong("failedFits"));
        s.requireNoOtherFields();
        return statistics;
    }

    private static int nonNegativeInt(JsonObject o, String name) throws InvalidLearnerFileException {
        int v = o.intValue(name);
        if (v < 0) {
            throw o.corrupted(o.path(name) + " must be >= 0, got " + v, null);
        }
        return v;
    }

    private static ContextState context(JsonObject c) throws InvalidLearnerFileException {
        long id = c.nonNegativeLong("id");
        int confidence = c.intValue("confidence");
        int absorbed = c.intValue("absorbed");
        double[] start = c.doubles("start");
        double[] end = c.doubles("end");
        double[][] coefficients = c.doubleArrays("coefficients");
        ArtificialSpread spread = ArtificialSpread.PAPER;
        if (c.has("artificialSpread")) {
            String name = c.string("artificialSpread");
            try {
                spread = ArtificialSpread.valueOf(name);
            } catch (IllegalArgumentException e) {
                throw c.corrupted(c.path("artificialSpread") + " must be one of "
                        + Arrays.toString(ArtificialSpread.values()) + ", got \"" + name + "\"", e);
            }
        }
        c.requireNoOtherFields();
        try {
            return new ContextState(id, start, end, confidence, coefficients, absorbed);
        } catch (IllegalArgumentException e) {
            throw c.corrupted(c.where() + ": " + e.getMessage(), e);
        }
    }
}
