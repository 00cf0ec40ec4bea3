package io.github.cnl.persist;

import static io.github.cnl.persist.JsonOutput.integer;
import static io.github.cnl.persist.JsonOutput.value;
import static io.github.cnl.persist.JsonOutput.values;

import io.github.cnl.core.ContextState;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerOption;
import io.github.cnl.core.LearnerOptions;
import io.github.cnl.core.LearnerState;
import io.github.cnl.core.LearnerStatistics;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Builds the JSON tree of one learner of a learner file of version {@link LearnerFile#VERSION}: the
 * object {@code {"config", "nextContextId", "random", "scales", "statistics", "lastPerceptions",
 * "contexts"}}, the fields in that order; {@code "lastPerceptions"} (the last situation learnt, which
 * the original implementation's exploitation reads) only when the learner holds one.
 */
final class LearnerJsonWriter {

    private LearnerJsonWriter() {
    }

    /**
     * @param state the state
     * @return its tree, for {@link JsonOutput#writeTree}
     */
    static Map<String, Object> learner(LearnerState state) {
        Map<String, Object> o = new LinkedHashMap<>();
        o.put("config", config(state.config()));
        o.put("nextContextId", integer(state.nextContextId()));
        List<Object> random = new ArrayList<>();
        for (long word : state.randomState()) {
            random.add(Long.toString(word));
        }
        o.put("random", random);
        Map<String, Object> scales = new LinkedHashMap<>();
        scales.put("perceptionMin", values(state.perceptionMin()));
        scales.put("perceptionMax", values(state.perceptionMax()));
        scales.put("outputMin", values(state.outputMin()));
        scales.put("outputMax", values(state.outputMax()));
        scales.put("referenceSpans", values(state.referenceSpans()));
        o.put("scales", scales);
        o.put("statistics", statistics(state.statistics()));
        if (state.lastPerceptions().length > 0) {
            o.put("lastPerceptions", values(state.lastPerceptions()));
        }
        List<Object> contexts = new ArrayList<>(state.contexts().size());
        for (ContextState c : state.contexts()) {
            contexts.add(context(c));
        }
        o.put("contexts", contexts);
        return o;
    }

    /**
     * The configuration: its shape, the options {@linkplain LearnerOption#alwaysWritten() always
     * written}, the seed, the fixed perception ranges if any, then the other options where they are
     * not their default (so that a learner of the paper's configuration keeps the file it had before
     * those options existed), each option in the order of {@link LearnerOptions#SCALARS}.
     */
    private static Map<String, Object> config(LearnerConfig c) {
        Map<String, Object> o = new LinkedHashMap<>();
        o.put("perceptions", integer(c.perceptions()));
        o.put("outputs", integer(c.outputs()));
        o.put("errorMargins", values(c.errorMargins()));
        for (LearnerOption<?> option : LearnerOptions.SCALARS) {
            if (option.alwaysWritten()) {
                o.put(option.name(), field(option.of(c)));
            }
        }
        o.put("seed", Long.toString(c.seed()));
        if (c.perceptionRanges() != null) {
            Map<String, Object> ranges = new LinkedHashMap<>();
            ranges.put("min", values(c.perceptionRanges().min()));
            ranges.put("max", values(c.perceptionRanges().max()));
            o.put("perceptionRanges", ranges);
        }
        for (LearnerOption<?> option : LearnerOptions.SCALARS) {
            Object value = option.of(c);
            if (!option.alwaysWritten() && !value.equals(option.defaultValue())) {
                o.put(option.name(), field(value));
            }
        }
        return o;
    }

    /** An option's value as a field: a number for a decimal or an integer, the constant's name for an enumeration. */
    private static Object field(Object value) {
        if (value instanceof Double d) {
            return value(d);
        }
        if (value instanceof Integer i) {
            return integer(i);
        }
        if (value instanceof Enum<?> e) {
            return e.name();
        }
        throw new IllegalStateException("a learner option of type " + value.getClass().getSimpleName()
                + " has no field form");
    }

    private static Map<String, Object> statistics(LearnerStatistics s) {
        Map<String, Object> o = new LinkedHashMap<>();
        o.put("learningCycles", integer(s.learningCycles()));
        o.put("contextsAlive", integer(s.contextsAlive()));
        o.put("contextsCreated", integer(s.contextsCreated()));
        o.put("contextsDestroyed", integer(s.contextsDestroyed()));
        o.put("extensions", integer(s.extensions()));
        o.put("goodPredictions", integer(s.goodPredictions()));
        o.put("badPredictions", integer(s.badPredictions()));
        o.put("endogenousProposed", integer(s.endogenousProposed()));
        o.put("endogenousKept", integer(s.endogenousKept()));
        o.put("neighborhoodSizeSum", integer(s.neighborhoodSizeSum()));
        o.put("failedFits", integer(s.failedFits()));
        return o;
    }

    private static Map<String, Object> context(ContextState c) {
        Map<String, Object> o = new LinkedHashMap<>();
        o.put("id", integer(c.id()));
        o.put("confidence", integer(c.confidence()));
        o.put("absorbed", integer(c.absorbed()));
        o.put("start", values(c.start()));
        o.put("end", values(c.end()));
        List<Object> models = new ArrayList<>();
        for (double[] row : c.models()) {
            models.add(values(row));
        }
        o.put("coefficients", models);
        return o;
    }
}
