package io.github.cnl.persist;

import com.fasterxml.jackson.core.JsonGenerator;
import io.github.cnl.core.ContextState;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerState;
import io.github.cnl.core.LearnerStatistics;
import java.io.IOException;
import java.io.OutputStream;

/** Writes a {@link LearnerState} as a learner file of version {@link LearnerFile#VERSION}. */
final class LearnerJsonWriter {

    private LearnerJsonWriter() {
    }

    /**
     * @param state the state
     * @param out where to write (flushed, not closed)
     * @throws IOException if writing fails
     */
    static void write(LearnerState state, OutputStream out) throws IOException {
        try (JsonGenerator g = JsonOutput.open(out)) {
            g.writeStartObject();
            g.writeStringField("format", LearnerFile.FORMAT);
            g.writeNumberField("version", LearnerFile.VERSION);
            config(g, state.config());
            g.writeNumberField("nextContextId", state.nextContextId());
            g.writeArrayFieldStart("random");
            for (long word : state.randomState()) {
                g.writeString(Long.toString(word));
            }
            g.writeEndArray();
            g.writeObjectFieldStart("scales");
            JsonOutput.writeDoubles(g, "perceptionMin", state.perceptionMin());
            JsonOutput.writeDoubles(g, "perceptionMax", state.perceptionMax());
            JsonOutput.writeDouble(g, "oracleMin", state.oracleMin());
            JsonOutput.writeDouble(g, "oracleMax", state.oracleMax());
            JsonOutput.writeDoubles(g, "referenceSpans", state.referenceSpans());
            g.writeEndObject();
            statistics(g, state.statistics());
            g.writeArrayFieldStart("contexts");
            for (ContextState c : state.contexts()) {
                context(g, c);
            }
            g.writeEndArray();
            g.writeEndObject();
            g.writeRaw('\n');
        }
    }

    private static void config(JsonGenerator g, LearnerConfig c) throws IOException {
        g.writeObjectFieldStart("config");
        g.writeNumberField("perceptions", c.perceptions());
        JsonOutput.writeDouble(g, "errorMargin", c.errorMargin());
        JsonOutput.writeDouble(g, "precisionRange", c.precisionRange());
        JsonOutput.writeDouble(g, "neighborhoodMultiplier", c.neighborhoodMultiplier());
        JsonOutput.writeDouble(g, "endogenousWeight", c.endogenousWeight());
        JsonOutput.writeDouble(g, "learningWeight", c.learningWeight());
        g.writeNumberField("youngSituations", c.youngSituations());
        g.writeStringField("predictionError", c.predictionError().name());
        JsonOutput.writeLongAsString(g, "seed", c.seed());
        g.writeEndObject();
    }

    private static void statistics(JsonGenerator g, LearnerStatistics s) throws IOException {
        g.writeObjectFieldStart("statistics");
        g.writeNumberField("learningCycles", s.learningCycles());
        g.writeNumberField("contextsAlive", s.contextsAlive());
        g.writeNumberField("contextsCreated", s.contextsCreated());
        g.writeNumberField("contextsDestroyed", s.contextsDestroyed());
        g.writeNumberField("extensions", s.extensions());
        g.writeNumberField("goodPredictions", s.goodPredictions());
        g.writeNumberField("badPredictions", s.badPredictions());
        g.writeNumberField("endogenousProposed", s.endogenousProposed());
        g.writeNumberField("endogenousKept", s.endogenousKept());
        g.writeNumberField("neighborhoodSizeSum", s.neighborhoodSizeSum());
        g.writeNumberField("failedFits", s.failedFits());
        g.writeEndObject();
    }

    private static void context(JsonGenerator g, ContextState c) throws IOException {
        g.writeStartObject();
        g.writeNumberField("id", c.id());
        g.writeNumberField("confidence", c.confidence());
        g.writeNumberField("absorbed", c.absorbed());
        JsonOutput.writeDoubles(g, "start", c.start());
        JsonOutput.writeDoubles(g, "end", c.end());
        JsonOutput.writeDoubles(g, "coefficients", c.coefficients());
        g.writeEndObject();
    }
}
