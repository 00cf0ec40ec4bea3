package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ArmPicturesTest {

    @Test
    void write_drawsTheArmTheContextsAndTheirTable(@TempDir Path dir) throws IOException {
        EpisodeParameters p = EpisodeParameters.builder().joints(2).trainingCycles(150).exploitationCycles(20)
                .seed(4).build();
        List<Path> files = ArmPictures.write(p, dir.resolve("pics"), "tiny");
        assertEquals(List.of("tiny-arm.png", "tiny-contexts-xy.png", "tiny-contexts.csv"),
                files.stream().map(f -> f.getFileName().toString()).toList());
        for (Path png : files.subList(0, 2)) {
            BufferedImage image = ImageIO.read(png.toFile());
            assertNotNull(image, png + " decodes");
            Set<Integer> colours = new HashSet<>();
            for (int x = 0; x < image.getWidth(); x += 3) {
                for (int y = 0; y < image.getHeight(); y += 3) {
                    colours.add(image.getRGB(x, y));
                }
            }
            assertTrue(colours.size() > 20, png + " is not blank: " + colours.size() + " colours");
        }
        List<String> rows = Files.readAllLines(files.get(2));
        assertTrue(rows.size() > 10, "one row per context and a header: " + rows.size());
    }

    @Test
    void severalArms_areDrawnInOrder_eachWithOnePrefix(@TempDir Path dir) throws IOException {
        EpisodeParameters.Builder tiny = EpisodeParameters.builder().joints(2).trainingCycles(150)
                .exploitationCycles(20).seed(4);
        List<Path> files = ArmPictures.write(List.of(ArmPictures.picture(tiny.build()),
                ArmPictures.picture(tiny.neighborhoodMultiplier(8).build())), dir, List.of("a", "b"));
        assertEquals(List.of("a-arm.png", "a-contexts-xy.png", "a-contexts.csv", "b-arm.png", "b-contexts-xy.png",
                "b-contexts.csv"), files.stream().map(f -> f.getFileName().toString()).toList());
        ArmPictures.Picture one = ArmPictures.picture(tiny.build());
        assertThrows(IllegalArgumentException.class, () -> ArmPictures.write(List.of(one), dir, List.of("a", "b")));
    }
}
