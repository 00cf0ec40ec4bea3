package io.github.cnl.persist;

import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.io.OutputStream;

/** Writes the arm sidecar of an {@link ArmModel} (format {@value ArmModelFile#FORMAT}). */
final class ArmSidecarWriter {

    private ArmSidecarWriter() {
    }

    /**
     * @param model the model whose arm to describe
     * @param out where to write (flushed, not closed)
     * @throws IOException if writing fails
     */
    static void write(ArmModel model, OutputStream out) throws IOException {
        try (JsonGenerator g = JsonOutput.open(out)) {
            g.writeStartObject();
            g.writeStringField("format", ArmModelFile.FORMAT);
            g.writeNumberField("version", ArmModelFile.VERSION);
            g.writeNumberField("joints", model.joints());
            JsonOutput.writeDouble(g, "armLength", model.armLength());
            g.writeStringField("angleUnit", model.angleUnit().name());
            g.writeEndObject();
            g.writeRaw('\n');
        }
    }
}
