// The page's words in English and Chinese (words_en.js, words_zh.js: the same keys, grouped by panel). Elements
// carry data-i18n="key"; code asks t("key") and fills a template's places with fill().
import { EN } from "./words_en.js";
import { ZH } from "./words_zh.js";

export const WORDS = { en: EN, zh: ZH };

let lang = "en";

export function t(key) {
  return WORDS[lang][key] ?? WORDS.en[key] ?? key;
}

// A template's {name} places filled from `values` (unknown names left as they are).
export function fill(template, values) {
  return template.replace(/\{(\w+)\}/g, (m, k) => (k in values ? String(values[k]) : m));
}

// A segment's or joint's name in words ("left knee"), from the core's name ("knee_l").
export function partName(name) {
  const key = `part_${name}`;
  return WORDS[lang][key] ?? WORDS.en[key] ?? name;
}

export function language() {
  return lang;
}

export function setLanguage(next) {
  lang = WORDS[next] ? next : "en";
  if (typeof document === "undefined") return; // words alone (node's tests), no page to relabel
  document.documentElement.lang = lang === "zh" ? "zh-CN" : "en";
  for (const el of document.querySelectorAll("[data-i18n]")) el.textContent = t(el.dataset.i18n);
  for (const el of document.querySelectorAll("[data-i18n-placeholder]")) el.placeholder = t(el.dataset.i18nPlaceholder);
  for (const el of document.querySelectorAll("[data-i18n-title]")) el.title = t(el.dataset.i18nTitle);
  for (const el of document.querySelectorAll("[data-i18n-label]"))
    el.setAttribute("aria-label", t(el.dataset.i18nLabel));
}
