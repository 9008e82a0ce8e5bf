// Runs `fn` with the page's words in another language, back in English after it whatever it throws.
import { setLanguage } from "../../../www/i18n.js";

export async function inLanguage(lang, fn) {
  setLanguage(lang);
  try {
    return await fn();
  } finally {
    setLanguage("en");
  }
}
