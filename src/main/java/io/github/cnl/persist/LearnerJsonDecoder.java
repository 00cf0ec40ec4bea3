package io.github.cnl.persist;

import io.github.cnl.core.ContextState;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerState;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.PredictionError;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Turns the root object of a learner file into a {@link LearnerState}, checking in this order: the
 * format name, the version, the configuration, the number of perceptions the caller expects, then
 * every other part. The validation of the core's records is reused and reported as corruption.
 */
final class LearnerJsonDecoder {

    private LearnerJsonDecoder() {
    }

    /**
     * @param root the root object
     * @param expectedPerceptions the number of perceptions required, or 0 for any
     * @return the state
     * @throws InvalidLearnerFileException if the file is refused; the message says why
     */
    static LearnerState decode(JsonObject root, int expectedPerceptions) throws InvalidLearnerFileException {
        checkFormat(root, LearnerFile.FORMAT, LearnerFile.VERSION);
        LearnerConfig config = config(root.object("config"));
        if (expectedPerceptions > 0 && config.perceptions() != expectedPerceptions) {
            throw new InvalidLearnerFileException(Reason.WRONG_PERCEPTIONS, root.file() + " holds a learner of "
                    + config.perceptions() + " perceptions; expected " + expectedPerceptions, null);
        }
        long nextContextId = root.nonNegativeLong("nextContextId");
        long[] random = root.longs("random");
        try {
            SeededRandom.fromState(random);
        } catch (IllegalArgumentException e) {
            throw root.corrupted("random: " + e.getMessage(), e);
        }
        JsonObject scales = root.object("scales");
        double[] perceptionMin = scales.doubles("perceptionMin");
        double[] perceptionMax = scales.doubles("perceptionMax");
        double oracleMin = scales.doubleValue("oracleMin");
        double oracleMax = scales.doubleValue("oracleMax");
        double[] referenceSpans = scales.doubles("referenceSpans");
        scales.requireNoOtherFields();
        LearnerStatistics statistics = statistics(root.object("statistics"));
        checkScales(scales, statistics.learningCycles() > 0, perceptionMin, perceptionMax, oracleMin, oracleMax,
                referenceSpans);
        List<ContextState> contexts = new ArrayList<>();
        for (JsonObject c : root.objects("contexts")) {
            contexts.add(context(c));
        }
        root.requireNoOtherFields();
        try {
            return new LearnerState(config, nextContextId, random, perceptionMin, perceptionMax, oracleMin, oracleMax,
                    referenceSpans, statistics, contexts);
        } catch (IllegalArgumentException e) {
            throw root.corrupted(e.getMessage(), e);
        }
    }

    /**
     * Checks the {@code "format"} and {@code "version"} fields of a cnl file.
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
        if (!actual.equals(format)) {
            throw new InvalidLearnerFileException(Reason.NOT_A_CNL_FILE,
                    root.file() + " is not " + kind + ": its \"format\" is \"" + actual + "\"", null);
        }
        int actualVersion = root.intValue("version");
        if (actualVersion != version) {
            throw new InvalidLearnerFileException(Reason.UNSUPPORTED_VERSION, root.file() + " has format version "
                    + actualVersion + "; this cnl reads version " + version, null);
        }
    }

    private static LearnerConfig config(JsonObject c) throws InvalidLearnerFileException {
        int perceptions = c.intValue("perceptions");
        double errorMargin = c.doubleValue("errorMargin");
        double precisionRange = c.doubleValue("precisionRange");
        double neighborhoodMultiplier = c.doubleValue("neighborhoodMultiplier");
        double endogenousWeight = c.doubleValue("endogenousWeight");
        double learningWeight = c.doubleValue("learningWeight");
        int youngSituations = c.intValue("youngSituations");
        String kind = c.string("predictionError");
        PredictionError predictionError;
        try {
            predictionError = PredictionError.valueOf(kind);
        } catch (IllegalArgumentException e) {
            throw c.corrupted(c.path("predictionError") + " must be one of " + Arrays.toString(PredictionError.values())
                    + ", got \"" + kind + "\"", e);
        }
        long seed = c.longValue("seed");
        c.requireNoOtherFields();
        try {
            return new LearnerConfig(perceptions, errorMargin, precisionRange, neighborhoodMultiplier, endogenousWeight,
                    learningWeight, youngSituations, predictionError, seed);
        } catch (IllegalArgumentException e) {
            throw c.corrupted("config: " + e.getMessage(), e);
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

    /**
     * The spans must be finite and positive; once a situation was seen, the minima and maxima must be
     * finite and ordered. Before that they are meaningless and anything is accepted.
     */
    private static void checkScales(JsonObject scales, boolean seen, double[] min, double[] max, double oracleMin,
            double oracleMax, double[] spans) throws InvalidLearnerFileException {
        for (int i = 0; i < spans.length; i++) {
            if (!(spans[i] > 0) || !Double.isFinite(spans[i])) {
                throw scales.corrupted(scales.path("referenceSpans") + "[" + i + "] must be finite and > 0, got "
                        + spans[i], null);
            }
        }
        if (!seen) {
            return;
        }
        for (int i = 0; i < Math.min(min.length, max.length); i++) {
            checkOrdered(scales, "perceptionMin[" + i + "]", min[i], "perceptionMax[" + i + "]", max[i]);
        }
        checkOrdered(scales, "oracleMin", oracleMin, "oracleMax", oracleMax);
    }

    private static void checkOrdered(JsonObject scales, String lowName, double low, String highName, double high)
            throws InvalidLearnerFileException {
        if (!Double.isFinite(low) || !Double.isFinite(high) || low > high) {
            throw scales.corrupted(scales.path(lowName) + " = " + low + " and " + scales.path(highName) + " = " + high
                    + " must be finite with min <= max once situations were learnt", null);
        }
    }

    private static ContextState context(JsonObject c) throws InvalidLearnerFileException {
        long id = c.nonNegativeLong("id");
        int confidence = c.intValue("confidence");
        int absorbed = c.intValue("absorbed");
        double[] start = c.doubles("start");
        double[] end = c.doubles("end");
        double[] coefficients = c.doubles("coefficients");
        c.requireNoOtherFields();
        try {
            return new ContextState(id, start, end, confidence, coefficients, absorbed);
        } catch (IllegalArgumentException e) {
            throw c.corrupted(c.where() + ": " + e.getMessage(), e);
        }
    }
}
