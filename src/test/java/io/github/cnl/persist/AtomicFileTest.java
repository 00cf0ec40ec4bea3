package io.github.cnl.persist;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AtomicFileTest {

    @TempDir
    Path dir;

    private List<Path> files() throws IOException {
        try (var list = Files.list(dir)) {
            return list.sorted().toList();
        }
    }

    @Test
    void write_newFile_holdsTheContentAndNothingElseRemains() throws IOException {
        Path target = dir.resolve("a.txt");
        AtomicFile.write(target, out -> out.write("hello".getBytes(StandardCharsets.UTF_8)));
        assertEquals("hello", Files.readString(target));
        assertEquals(List.of(target), files());
    }

    @Test
    void write_relativeTarget_isResolvedAgainstTheWorkingDirectory() throws IOException {
        Path target = Path.of("target", "atomic-file-test-" + ProcessHandle.current().pid() + ".txt");
        try {
            AtomicFile.write(target, out -> out.write(1));
            assertEquals(1, Files.size(target));
        } finally {
            Files.deleteIfExists(target);
        }
    }

    @Test
    void write_contentFailingMidway_keepsThePreviousFileAndRemovesTheTemporary() throws IOException {
        Path target = dir.resolve("model.json");
        Files.writeString(target, "previous save");
        IOException boom = new IOException("disk full");
        IOException thrown = assertThrows(IOException.class, () -> AtomicFile.write(target, out -> {
            out.write(new byte[100_000]);
            throw boom;
        }));
        assertSame(boom, thrown);
        assertEquals("previous save", Files.readString(target));
        assertEquals(List.of(target), files());
    }

    @Test
    void write_contentThrowingUnchecked_keepsThePreviousFileAndRemovesTheTemporary() throws IOException {
        Path target = dir.resolve("model.json");
        Files.writeString(target, "previous save");
        assertThrows(UncheckedIOException.class, () -> AtomicFile.write(target, out -> {
            out.write(42);
            throw new UncheckedIOException(new IOException("interrupted"));
        }));
        assertEquals("previous save", Files.readString(target));
        assertEquals(List.of(target), files());
    }

    @Test
    void write_staleTemporaryOfACrashedSave_isLeftAloneAndAnotherNameUsed() throws IOException {
        Path target = dir.resolve("m.json");
        Path stale = dir.resolve(".m.json." + ProcessHandle.current().pid() + "-0.tmp");
        Files.writeString(stale, "stale");
        AtomicFile.write(target, out -> out.write('x'));
        assertEquals("x", Files.readString(target));
        assertEquals(List.of(stale, target), files());
    }
}
