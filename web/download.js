// "Download these faces": the environment the page draws with, as the six files of a layout for a
// student's own program (the core writes them: core/face_files.hpp, in the environment module),
// in one .zip made by fflate (npm; bundled into the site's download.js, loaded when asked for), so
// that the browser asks once, not six times.
import {zipSync} from 'fflate';

// `faces`: main.js's six faces (GL order); `environment()`: the environment module. Resolves to the
// names of the files in the zip it downloads.
export async function downloadFaces(faces, environment, layout = 'course') {
  const {faceFiles} = await environment();
  const files = await faceFiles(faces, layout);
  // Stored, not deflated: PNG and run-length .hdr are compressed already.
  const zip = zipSync(Object.fromEntries(files.map(({name, bytes}) => [name, [bytes, {level: 0}]])));
  const link = document.createElement('a');
  link.href = URL.createObjectURL(new Blob([zip], {type: 'application/zip'}));
  link.download = `envmap-faces-${layout}.zip`;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  return files.map((file) => file.name);
}
